/* Huge and degenerate input (never crash, never hang, draw what the spec
 * says): vertices at 1e30 and -1e30 (clipped, the visible part drawn), a
 * triangle spanning 1e10 pixels, zero-area triangles (collinear, all three
 * the same), zero-length lines, NaN and infinite vertices (the primitive is
 * dropped or clipped away: llvmpipe draws nothing for them), and a
 * degenerate w = 0 vertex. */
// conformance-class: filled
// conformance-case: 64x64 huge
// conformance-case: 128x96 huge
// conformance-case: 64x64 degenerate
// conformance-case: 64x64 nan
// conformance-case: 96x96 inf
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  if (harness_variant(&h, "huge")) {
    glColor3f(1, 0, 0), glVertex2f(-1e30f, -0.5f);
    glColor3f(0, 1, 0), glVertex2f(0.5f, -0.9f);
    glColor3f(0, 0, 1), glVertex2f(0.3f, 1e30f);
    glColor3f(1, 1, 0), glVertex2f(0.6f, 0.1f);
    glColor3f(1, 1, 0), glVertex2f(1e10f, 0.2f);
    glColor3f(0, 1, 1), glVertex2f(0.7f, 0.9f);
    glColor3f(0.5f, 0.5f, 0.5f), glVertex3f(-0.9f, 0.6f, 0);
    glColor3f(0.5f, 0.5f, 0.5f), glVertex3f(-0.5f, 0.6f, 1e30f); /* far beyond z: clipped */
    glColor3f(0.5f, 0.5f, 0.5f), glVertex3f(-0.7f, 0.95f, 0);
  } else if (harness_variant(&h, "degenerate")) {
    glColor3f(1, 0, 0), glVertex2f(-0.9f, -0.9f), glVertex2f(0, 0), glVertex2f(0.9f, 0.9f);
    glColor3f(0, 1, 0), glVertex2f(0.2f, 0.2f), glVertex2f(0.2f, 0.2f), glVertex2f(0.2f, 0.2f);
    glColor3f(0, 0, 1), glVertex2f(-0.5f, 0.5f), glVertex2f(0.5f, 0.5f), glVertex2f(0.5f, 0.5f);
    glColor3f(1, 1, 1), glVertex2f(-0.3f, -0.6f), glVertex2f(0.6f, -0.6f), glVertex2f(0.1f, -0.2f);
  } else {
    float bad = harness_variant(&h, "nan") ? nanf("") : INFINITY;
    glColor3f(1, 0, 0), glVertex2f(-0.9f, -0.9f), glVertex2f(bad, 0), glVertex2f(0.9f, -0.8f);
    glColor3f(0, 1, 0), glVertex2f(-0.9f, 0.1f), glVertex2f(0.9f, 0.1f), glVertex3f(0, 0.9f, bad);
    glColor3f(0, 0, 1), glVertex4f(-0.5f, -0.5f, 0, bad), glVertex2f(0.5f, 0.5f),
        glVertex2f(-0.5f, 0.5f);
    glColor3f(1, 1, 1), glVertex2f(0.4f, -0.4f), glVertex2f(0.8f, -0.4f), glVertex2f(0.6f, -0.1f);
    glColor3f(1, 0, 1), glVertex4f(0.1f, -0.3f, 0, 0), glVertex2f(0.3f, -0.3f),
        glVertex2f(0.2f, -0.1f); /* w = 0 */
  }
  glEnd();
  /* Zero-length and long lines. Mesa 22.3's llvmpipe drops a line whose
   * endpoints lie beyond about 1e9 (clip coordinates, w = 1) instead of
   * drawing its visible part as the spec asks (probe: a horizontal line at
   * +-1e7 draws, at +-1e9 vanishes), so the differential line stays at 1e7
   * and the spec's behaviour for larger ones belongs to Candela's own tests.
   * The triangles above do reach 1e30: llvmpipe clips those correctly. */
  glBegin(GL_LINES);
  glColor3f(1, 1, 1), glVertex2f(0, -0.95f), glVertex2f(0, -0.95f);
  glColor3f(0.2f, 1, 0.5f), glVertex2f(-1e7f, -0.97f), glVertex2f(1e7f, -0.97f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(1e30f, 1e30f);
  glVertex2f(nanf(""), 0);
  glEnd();
  glFinish();
  return harness_finish(&h);
}
