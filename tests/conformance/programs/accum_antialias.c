/* Scene antialiasing with the accumulation buffer, as the Red Book's
 * accanti/accpersp: the scene drawn n times with the projection shifted by
 * a subpixel jitter, each pass added with glAccum(GL_ACCUM, 1/n) (the first
 * one with GL_LOAD in the "load" variant), the sum returned with
 * glAccum(GL_RETURN, 1). "mask": the return through a colour mask and a
 * scissor box (both restrict GL_RETURN; the scissor also GL_ACCUM and the
 * clear). "scale": returned at 1.6, clamped. */
// conformance-class: filled
// conformance-case: 64x64
// conformance-case: 96x72 load
// conformance-case: 80x80 mask
// conformance-case: 72x56 scale
#include <math.h>
#include <stdlib.h>

#include "accum_scene.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  accum_begin(&h);
  const int passes = harness_variant(&h, "load") ? 16 : 8;
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.05f, 0.05f, 0.15f, 1.0f);
  glClearAccum(0.1f, 0.0f, 0.2f, 0.5f);
  glClear(GL_ACCUM_BUFFER_BIT);
  if (harness_variant(&h, "mask")) {
    /* Only the scissored box is cleared and accumulated. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(h.width / 5, h.height / 6, h.width / 2, h.height * 2 / 3);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
  }
  for (int k = 0; k < passes; ++k) {
    float dx, dy;
    accum_jitter(k, passes, &dx, &dy);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    accum_frustum(&h, dx, dy, 0.0f, 0.0f, 5.0f);
    accum_draw_scene(10.0f);
    if (k == 0 && harness_variant(&h, "load"))
      glAccum(GL_LOAD, 1.0f / (float)passes);
    else
      glAccum(GL_ACCUM, 1.0f / (float)passes);
  }
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "mask")) glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, harness_variant(&h, "scale") ? 1.6f : 1.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  return harness_finish(&h);
}
