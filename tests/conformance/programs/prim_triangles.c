/* GL_TRIANGLES: a mesh of small triangles of both orientations sharing
 * edges (no gaps, no double hits: the fill rule of §3.5.1), vertices on pixel
 * centres and edges, thin slivers, and a trailing incomplete triangle (two
 * extra vertices are ignored). Smooth colours. */
// conformance-class: filled
// conformance-case: 64x64
// conformance-case: 128x80
// conformance-case: 256x256
// conformance-case: 64x64 flat
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 8, 0, 8, -1, 1);
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) {
      float x = 1 + i, y = 1 + j;
      glColor3f(i / 5.0f, j / 5.0f, 0.3f);
      glVertex2f(x, y);
      glColor3f(1, 0.2f, i / 5.0f);
      glVertex2f(x + 1, y);
      glColor3f(0.2f, 1, j / 5.0f);
      glVertex2f(x + 1, y + 1);
      glColor3f(0.8f, 0.8f, 0.1f);
      glVertex2f(x, y);
      glVertex2f(x + 1, y + 1);
      glColor3f(0.1f, 0.4f, 1);
      glVertex2f(x, y + 1);
    }
  glColor3f(1, 1, 1); /* a sliver along the bottom */
  glVertex2f(0.1f, 0.2f);
  glVertex2f(7.9f, 0.3f);
  glVertex2f(4.0f, 0.45f);
  glVertex2f(0, 7); /* incomplete: ignored */
  glVertex2f(1, 8);
  glEnd();
  return harness_finish(&h);
}
