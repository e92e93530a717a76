/* GL_LINES: a star of lines in every octant from the centre, plus
 * axis-aligned lines on pixel centres and edges, and short (sub-pixel) lines:
 * the diamond-exit rule (§3.4.1) and per-vertex colour interpolation. */
// conformance-class: lines
// conformance-case: 64x64
// conformance-case: 128x96
// conformance-case: 200x200 flat
// conformance-case: 256x192
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, h.width, 0, h.height, -1, 1);
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT);
  float cx = h.width * 0.5f + 0.3f, cy = h.height * 0.5f + 0.1f;
  float r = (h.width < h.height ? h.width : h.height) * 0.42f;
  glBegin(GL_LINES);
  for (int k = 0; k < 24; ++k) {
    float a = k * 6.2831853f / 24 + 0.05f;
    glColor3f(1, 1, 1);
    glVertex2f(cx + 3 * cosf(a), cy + 3 * sinf(a));
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), k / 24.0f);
    glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
  }
  glColor3f(1, 0, 0); /* horizontal on a centre row and on an edge row */
  glVertex2f(1.5f, 1.5f);
  glVertex2f(h.width - 1.5f, 1.5f);
  glVertex2f(1.0f, 4.0f);
  glVertex2f(h.width - 1.0f, 4.0f);
  glColor3f(0, 1, 0); /* vertical */
  glVertex2f(1.5f, 6.0f);
  glVertex2f(1.5f, h.height - 1.0f);
  glVertex2f(4.0f, 6.0f);
  glVertex2f(4.0f, h.height - 1.0f);
  glColor3f(1, 1, 0); /* sub-pixel lines */
  glVertex2f(8.2f, 8.2f);
  glVertex2f(8.7f, 8.4f);
  glVertex2f(10.5f, 10.5f);
  glVertex2f(11.5f, 10.5f);
  glEnd();
  return harness_finish(&h);
}
