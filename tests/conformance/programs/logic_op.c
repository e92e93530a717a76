/* glLogicOp with GL_COLOR_LOGIC_OP: the sixteen operations, one column
 * each, drawing smooth colour bars over a backdrop of horizontal colour
 * bands; with the logic op enabled, blending is bypassed (one variant
 * enables both). */
// conformance-class: exact
// conformance-case: 128x64
// conformance-case: 128x64 with_blend
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  for (int band = 0; band < 8; ++band) {
    glColor4f((band & 1) ? 0.9f : 0.2f, (band & 2) ? 0.7f : 0.1f, (band & 4) ? 0.8f : 0.3f,
              0.125f * (float)band);
    const float y = -1 + band * 0.25f;
    glRectf(-1, y, 1, y + 0.25f);
  }
  if (harness_variant(&h, "with_blend")) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
  }
  glEnable(GL_COLOR_LOGIC_OP);
  for (int op = 0; op < 16; ++op) {
    glLogicOp(GL_CLEAR + op);
    const float x = -1 + op * 0.125f;
    glBegin(GL_QUADS);
    glColor4f(1, 0.5f, 0, 1), glVertex2f(x, -0.9f);
    glColor4f(0, 1, 0.5f, 0.5f), glVertex2f(x + 0.1f, -0.9f);
    glColor4f(0.3f, 0, 1, 0), glVertex2f(x + 0.1f, 0.9f);
    glColor4f(0.6f, 0.6f, 0.6f, 1), glVertex2f(x, 0.9f);
    glEnd();
  }
  return harness_finish(&h);
}
