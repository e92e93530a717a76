/* glPointSize: aliased points of sizes 1 to 10 and fractional sizes (the
 * spec rounds the size of an aliased point; even sizes centre on a pixel
 * corner, odd ones on a pixel centre), at sub-pixel positions; and wide
 * points at the window border: kept whole-or-nothing by their centre
 * (§2.12), so a centre just outside draws nothing, just inside draws the
 * part inside. */
// conformance-class: points
// conformance-case: 64x64
// conformance-case: 128x96
// conformance-case: 128x128 fractional
// conformance-case: 48x40 border
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, h.width, 0, h.height, -1, 1);
  if (harness_variant(&h, "border")) {
    glPointSize(7);
    glBegin(GL_POINTS);
    for (int k = 0; k < 6; ++k) {
      float in = 0.5f + k * 0.3f, out = -0.2f - k * 0.3f; /* centre inside / outside */
      glColor3f(1, k / 5.0f, 0);
      glVertex2f(in, 4.5f + 6 * k), glVertex2f(h.width - in, 4.5f + 6 * k);
      glColor3f(0, k / 5.0f, 1);
      glVertex2f(out, 7.5f + 6 * k), glVertex2f(h.width - out, 7.5f + 6 * k);
      glVertex2f(10.5f + 5 * k, out), glVertex2f(12.5f + 5 * k, h.height - out);
      glColor3f(0, 1, k / 5.0f);
      glVertex2f(12.5f + 5 * k, in), glVertex2f(10.5f + 5 * k, h.height - in);
    }
    glEnd();
    return harness_finish(&h);
  }
  int fractional = harness_variant(&h, "fractional");
  for (int k = 0; k < 10; ++k) {
    float size = fractional ? 0.6f + k * 0.75f : 1.0f + k;
    glPointSize(size);
    glBegin(GL_POINTS);
    for (int j = 0; j < 4; ++j) {
      glColor3f(k / 9.0f, j / 3.0f, 1 - k / 9.0f);
      float x = 6 + k * (h.width - 12) / 10.0f, y = 6 + j * (h.height - 12) / 4.0f;
      glVertex2f(x + 0.25f * j, y + 0.3f * j);
    }
    glEnd();
  }
  return harness_finish(&h);
}
