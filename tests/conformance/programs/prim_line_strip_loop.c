/* GL_LINE_STRIP and GL_LINE_LOOP: a zig-zag strip and a closed star loop;
 * shared vertices are drawn once (the strip's interior vertices are not
 * doubled; the loop closes). Also a 1-vertex strip and loop (draw nothing). */
// conformance-class: lines
// conformance-case: 64x64 strip
// conformance-case: 64x64 loop
// conformance-case: 150x100 strip
// conformance-case: 150x100 loop
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLenum mode = harness_variant(&h, "loop") ? GL_LINE_LOOP : GL_LINE_STRIP;
  glBegin(mode);
  for (int k = 0; k < 9; ++k) {
    float a = k * 6.2831853f * 4 / 9;
    glColor3f(k / 8.0f, 1 - k / 8.0f, 0.5f);
    glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
  }
  glEnd();
  glBegin(mode);
  glColor3f(1, 1, 1);
  for (int k = 0; k < 8; ++k) glVertex2f(-0.95f + k * 0.25f, (k & 1) ? -0.95f : -0.7f);
  glEnd();
  glBegin(mode); /* one vertex: nothing */
  glVertex2f(0, 0);
  glEnd();
  return harness_finish(&h);
}
