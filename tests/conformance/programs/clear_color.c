/* glClear with glClearColor: the simplest case, and the harness's smoke test.
 * Variants pick colours whose 8-bit rounding is exact or on a half step. */
// conformance-class: exact
// conformance-case: 64x64
// conformance-case: 100x37 half
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  if (harness_variant(&h, "half"))
    glClearColor(0.5f, 0.25f, 1.0f / 510.0f, 0.75f);
  else
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  return harness_finish(&h);
}
