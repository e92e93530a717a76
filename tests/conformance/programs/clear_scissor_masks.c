/* glClear restricted by the scissor box and the colour mask, several clears
 * layered; a depth clear inside a scissor box then a draw with the depth
 * test shows where the depth was cleared; clears of an empty box do
 * nothing; clear colours outside [0, 1] clamp. */
// conformance-class: exact
// conformance-case: 64x64 layers
// conformance-case: 100x60 layers
// conformance-case: 64x64 depth
// conformance-case: 64x64 clamp
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  int w = h.width, hh = h.height;
  glClearColor(0, 0, 0.4f, 1);
  glClearDepth(1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  if (harness_variant(&h, "layers")) {
    for (int k = 0; k < 5; ++k) {
      glScissor(k * w / 10, k * hh / 12, w - k * w / 5, hh - k * hh / 6);
      glColorMask(k != 1, k != 2, k != 3, GL_TRUE);
      glClearColor(k & 1 ? 1.0f : 0.2f, k & 2 ? 1.0f : 0.4f, k & 4 ? 1.0f : 0.6f, 1);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glScissor(3, 3, 0, 0);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* empty box: nothing */
  } else if (harness_variant(&h, "depth")) {
    glScissor(0, 0, w, hh);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT); /* everything at depth 0 ... */
    glScissor(w / 4, hh / 4, w / 2, hh / 3);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT); /* ... except this box */
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0.5f, 0);
    glRectf(-1, -1, 1, 1); /* z = 0 -> depth 0.5: passes only in the box */
  } else {
    glScissor(0, 0, w / 2, hh);
    glClearColor(-1, 2, 0.5f, 3);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(w / 2, 0, w / 2, hh);
    glClearColor(1e30f, -1e30f, 0.25f, -2);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  return harness_finish(&h);
}
