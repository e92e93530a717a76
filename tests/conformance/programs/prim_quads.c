/* GL_QUADS and GL_QUAD_STRIP: axis-aligned, rotated and non-planar-looking
 * (bow-tie free) quads with smooth colours; incomplete trailing vertices are
 * ignored (a quad needs 4, a quad strip step 2). */
// conformance-class: filled
// conformance-case: 64x64 quads
// conformance-case: 64x64 quad_strip
// conformance-case: 150x110 quads
// conformance-case: 150x110 quad_strip
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "quads")) {
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0), glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0), glVertex2f(-0.1f, -0.9f);
    glColor3f(0, 0, 1), glVertex2f(-0.1f, -0.1f);
    glColor3f(1, 1, 0), glVertex2f(-0.9f, -0.1f);
    glColor3f(0, 1, 1), glVertex2f(0.5f, -0.95f);
    glColor3f(1, 0, 1), glVertex2f(0.95f, -0.5f);
    glColor3f(1, 1, 1), glVertex2f(0.5f, -0.05f);
    glColor3f(0.3f, 0.3f, 0.3f), glVertex2f(0.05f, -0.5f);
    glColor3f(1, 0.5f, 0), glVertex2f(-0.8f, 0.1f); /* a convex kite */
    glColor3f(0, 0.5f, 1), glVertex2f(0.9f, 0.2f);
    glColor3f(0.5f, 1, 0), glVertex2f(0.7f, 0.9f);
    glColor3f(1, 0, 0.5f), glVertex2f(-0.6f, 0.6f);
    glVertex2f(0, 0); /* incomplete */
    glVertex2f(1, 0);
    glVertex2f(1, 1);
    glEnd();
  } else {
    glBegin(GL_QUAD_STRIP);
    for (int k = 0; k < 9; ++k) {
      float x = -0.9f + k * 0.22f;
      glColor3f(k / 8.0f, 0.2f, 1 - k / 8.0f);
      glVertex2f(x, -0.7f + 0.05f * k);
      glColor3f(1 - k / 8.0f, 1, k / 8.0f);
      glVertex2f(x + 0.03f, 0.6f - 0.04f * k);
    }
    glVertex2f(0.95f, 0.95f); /* odd trailing vertex: ignored */
    glEnd();
  }
  return harness_finish(&h);
}
