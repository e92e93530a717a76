/* glPointSize: aliased points of sizes 1 to 10 and fractional sizes (the
 * spec rounds the size of an aliased point; even sizes centre on a pixel
 * corner, odd ones on a pixel centre), at sub-pixel positions. */
// conformance-class: points
// conformance-case: 64x64
// conformance-case: 128x96
// conformance-case: 128x128 fractional
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, h.width, 0, h.height, -1, 1);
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
