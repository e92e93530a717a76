/* GL_POLYGON: convex polygons with 3 to 12 vertices, smooth colours (the
 * spec leaves the interpolation of >3 vertices free; llvmpipe fans from the
 * first vertex), a polygon with 2 vertices (nothing) and one with repeated
 * vertices. */
// conformance-class: filled
// conformance-case: 64x64
// conformance-case: 180x120
// conformance-case: 100x100 flat
#include <math.h>

#include "harness.h"

static void ngon(float cx, float cy, float r, int n) {
  glBegin(GL_POLYGON);
  for (int k = 0; k < n; ++k) {
    float a = k * 6.2831853f / n + 0.2f;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)k / n);
    glVertex2f(cx + r * cosf(a), cy + r * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT);
  for (int n = 3; n <= 11; ++n)
    ngon(-0.66f + ((n - 3) % 3) * 0.66f, -0.66f + ((n - 3) / 3) * 0.66f, 0.3f, n);
  glBegin(GL_POLYGON); /* two vertices: nothing */
  glVertex2f(-1, 1);
  glVertex2f(1, -1);
  glEnd();
  glBegin(GL_POLYGON); /* repeated vertices */
  glColor3f(1, 1, 1);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.99f, 0.9f);
  glVertex2f(0.99f, 0.99f);
  glVertex2f(0.99f, 0.99f);
  glEnd();
  return harness_finish(&h);
}
