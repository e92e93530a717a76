/* glShadeModel on lines and points: under GL_FLAT a line segment takes the
 * colour of its second vertex (lines: 2i+2, strips and loops: i+1, the
 * closing loop segment: the first vertex); under GL_SMOOTH colours
 * interpolate along the line. Points carry their own colour either way. */
// conformance-class: lines
// conformance-case: 64x64 flat
// conformance-case: 64x64 smooth
// conformance-case: 128x128 flat
// conformance-case: 128x128 smooth
#include "harness.h"

static int next_colour = 0;
static void vertex(float x, float y) {
  int k = next_colour++;
  glColor3f((k % 3) / 2.0f, ((k / 3) % 3) / 2.0f, 1 - ((k / 9) % 3) / 2.0f);
  glVertex2f(x, y);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(harness_variant(&h, "flat") ? GL_FLAT : GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 2, 0, 2, -1, 1);
  glBegin(GL_LINES);
  for (int k = 0; k < 4; ++k) vertex(0.1f, 0.1f + 0.2f * k), vertex(0.9f, 0.15f + 0.2f * k);
  glEnd();
  glBegin(GL_LINE_STRIP);
  for (int k = 0; k < 6; ++k) vertex(1.1f + 0.16f * k, (k & 1) ? 0.9f : 0.1f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  vertex(0.1f, 1.1f), vertex(0.9f, 1.2f), vertex(0.8f, 1.9f), vertex(0.2f, 1.7f);
  glEnd();
  glPointSize(3);
  glBegin(GL_POINTS);
  for (int k = 0; k < 16; ++k) vertex(1.15f + 0.2f * (k % 4), 1.15f + 0.2f * (k / 4));
  glEnd();
  return harness_finish(&h);
}
