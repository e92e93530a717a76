/* glShadeModel on filled primitives: GL_FLAT takes the provoking vertex of
 * each primitive (spec 2.1 table 2.2: the last vertex of a triangle, of each
 * strip/fan triangle (i+2), the last of each quad, the last of each
 * quad-strip quad (2i+2), the first of a polygon); GL_SMOOTH interpolates.
 * Every vertex has its own colour so the provoking choice shows. */
// conformance-class: filled
// conformance-case: 64x64 flat
// conformance-case: 64x64 smooth
// conformance-case: 160x120 flat
// conformance-case: 160x120 smooth
// conformance-case: 256x240 smooth
#include "harness.h"

static int next_colour = 0;
static void vertex(float x, float y) {
  int k = next_colour++;
  glColor3f((k % 3) / 2.0f, ((k / 3) % 3) / 2.0f, ((k / 9) % 3) / 2.0f);
  glVertex2f(x, y);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(harness_variant(&h, "flat") ? GL_FLAT : GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 3, 0, 2, -1, 1);
  glBegin(GL_TRIANGLES);
  vertex(0.05f, 0.05f), vertex(0.95f, 0.1f), vertex(0.5f, 0.9f);
  vertex(0.05f, 0.2f), vertex(0.4f, 0.95f), vertex(0.05f, 0.95f);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k < 6; ++k) vertex(1.05f + 0.18f * k, (k & 1) ? 0.9f : 0.1f);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  vertex(2.5f, 0.1f);
  for (int k = 0; k < 5; ++k) vertex(2.05f + 0.22f * k, 0.9f - 0.1f * (k & 1));
  glEnd();
  glBegin(GL_QUADS);
  vertex(0.1f, 1.1f), vertex(0.9f, 1.1f), vertex(0.9f, 1.5f), vertex(0.1f, 1.5f);
  vertex(0.1f, 1.55f), vertex(0.9f, 1.55f), vertex(0.8f, 1.95f), vertex(0.2f, 1.95f);
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (int k = 0; k < 4; ++k) vertex(1.1f + 0.27f * k, 1.1f), vertex(1.1f + 0.27f * k, 1.9f);
  glEnd();
  glBegin(GL_POLYGON);
  vertex(2.5f, 1.05f), vertex(2.95f, 1.3f), vertex(2.9f, 1.8f), vertex(2.5f, 1.95f),
      vertex(2.1f, 1.7f), vertex(2.1f, 1.25f);
  glEnd();
  return harness_finish(&h);
}
