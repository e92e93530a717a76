/* glLineStipple with GL_LINE_STIPPLE: several patterns and repeat factors;
 * the pattern restarts at each GL_LINES segment but continues along a line
 * strip and a loop (§3.4.2); also stippled wide lines and polygon outlines. */
// conformance-class: lines
// conformance-case: 64x64 lines
// conformance-case: 128x128 lines
// conformance-case: 128x128 strip
// conformance-case: 96x96 wide
// conformance-case: 96x96 outline
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 1, 0, 1, -1, 1);
  glEnable(GL_LINE_STIPPLE);
  static const GLushort patterns[6] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47, 0xFFFF, 0x8001};
  if (harness_variant(&h, "lines") || harness_variant(&h, "wide")) {
    if (harness_variant(&h, "wide")) glLineWidth(3);
    for (int k = 0; k < 6; ++k) {
      glLineStipple(1 + k % 3, patterns[k]);
      glBegin(GL_LINES);
      glColor3f(1, k / 5.0f, 0);
      glVertex2f(0.05f, 0.08f + k * 0.15f), glVertex2f(0.95f, 0.1f + k * 0.15f);
      glColor3f(0, 1, k / 5.0f);
      glVertex2f(0.05f + k * 0.02f, 0.12f + k * 0.15f), glVertex2f(0.5f, 0.2f + k * 0.15f);
      glEnd();
    }
  } else if (harness_variant(&h, "strip")) {
    glLineStipple(2, 0x3F07);
    glBegin(GL_LINE_STRIP);
    for (int k = 0; k < 8; ++k)
      glColor3f(1, k / 7.0f, 0), glVertex2f(0.05f + k * 0.12f, (k & 1) ? 0.45f : 0.05f);
    glEnd();
    glLineStipple(1, 0x0F0F);
    glBegin(GL_LINE_LOOP);
    glColor3f(0, 1, 1);
    glVertex2f(0.1f, 0.55f), glVertex2f(0.9f, 0.6f), glVertex2f(0.8f, 0.95f),
        glVertex2f(0.2f, 0.9f);
    glEnd();
  } else {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(3, 0x5555);
    glColor3f(1, 1, 1);
    glBegin(GL_POLYGON);
    glVertex2f(0.1f, 0.1f), glVertex2f(0.9f, 0.15f), glVertex2f(0.85f, 0.9f),
        glVertex2f(0.2f, 0.8f);
    glEnd();
    glLineStipple(1, 0x00FF);
    glColor3f(1, 0, 1);
    glRectf(0.3f, 0.3f, 0.7f, 0.6f);
  }
  return harness_finish(&h);
}
