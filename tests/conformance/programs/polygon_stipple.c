/* glPolygonStipple with GL_POLYGON_STIPPLE: a 32x32 pattern anchored at the
 * window origin (not at the polygon), over triangles, quads and a rect;
 * the pattern is read through the unpack state (GL_UNPACK_LSB_FIRST in one
 * variant); disabled stipple draws solid. */
// conformance-class: filled
// conformance-case: 64x64 checker
// conformance-case: 128x96 checker
// conformance-case: 96x96 lsb_first
// conformance-case: 64x64 off
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0.3f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte pattern[128];
  for (int row = 0; row < 32; ++row)
    for (int b = 0; b < 4; ++b) /* diagonal stripes plus a solid first column byte */
      pattern[row * 4 + b] =
          b == 0 ? (GLubyte)(0xF0 >> (row % 5)) : (GLubyte)(0x11 << ((row + b) % 4));
  if (harness_variant(&h, "lsb_first")) glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPolygonStipple(pattern);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  if (!harness_variant(&h, "off")) glEnable(GL_POLYGON_STIPPLE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex2f(-0.9f, -0.9f);
  glColor3f(0, 1, 0), glVertex2f(0.3f, -0.8f);
  glColor3f(0, 0, 1), glVertex2f(-0.4f, 0.4f);
  glEnd();
  glColor3f(1, 1, 0);
  glRectf(0.05f, 0.05f, 0.95f, 0.95f);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1), glVertex2f(-0.9f, 0.5f), glVertex2f(-0.1f, 0.5f);
  glColor3f(0, 1, 1), glVertex2f(-0.1f, 0.95f), glVertex2f(-0.9f, 0.95f);
  glEnd();
  return harness_finish(&h);
}
