/* GL_POINTS: a grid of 1-pixel points at pixel centres, on pixel edges and at
 * sub-pixel offsets, each with its own colour (point rasterization, §3.3). */
// conformance-class: points
// conformance-case: 64x64
// conformance-case: 97x61
// conformance-case: 128x128 offset
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, h.width, 0, h.height, -1, 1);
  float offset = harness_variant(&h, "offset") ? 0.37f : 0.0f;
  glBegin(GL_POINTS);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      glColor3f(i / 11.0f, j / 11.0f, 1.0f - i / 22.0f);
      /* alternate centre (.5), edge (.0) and quarter (.25) positions */
      float fx = (i % 3 == 0) ? 0.5f : (i % 3 == 1) ? 0.0f : 0.25f;
      float fy = (j % 3 == 0) ? 0.5f : (j % 3 == 1) ? 0.0f : 0.75f;
      glVertex2f(2 + i * (h.width - 4) / 12 + fx + offset,
                 2 + j * (h.height - 4) / 12 + fy + offset);
    }
  glEnd();
  return harness_finish(&h);
}
