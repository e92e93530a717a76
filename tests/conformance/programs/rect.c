/* glRect{s,i,f,d}[v]: rectangles in each type, with reversed corners
 * (clockwise: culled when back faces are culled), on pixel edges and centres,
 * and zero-width ones (nothing). */
// conformance-class: filled
// conformance-case: 64x64
// conformance-case: 111x77
// conformance-case: 64x64 cull
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "cull")) glEnable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  glColor3f(1, 0, 0);
  glRecti(2, 2, 20, 14);
  glColor3f(0, 1, 0);
  glRects(40, 2, 22, 14); /* reversed x: clockwise */
  glColor3f(0, 0, 1);
  glRectf(2.5f, 16.5f, 20.5f, 30.5f);
  glColor3f(1, 1, 0);
  glRectd(22.25, 30.75, 40.75, 16.25); /* reversed y */
  GLint iv0[2] = {42, 2}, iv1[2] = {62, 30};
  GLfloat fv0[2] = {2.0f, 33.0f}, fv1[2] = {30.0f, 62.0f};
  GLdouble dv0[2] = {62.0, 62.0}, dv1[2] = {32.0, 33.0};
  GLshort sv0[2] = {10, 40}, sv1[2] = {10, 60};
  glColor3f(1, 0, 1);
  glRectiv(iv0, iv1);
  glColor3f(0, 1, 1);
  glRectfv(fv0, fv1);
  glColor3f(1, 1, 1);
  glRectdv(dv0, dv1);
  glColor3f(1, 0.5f, 0);
  glRectsv(sv0, sv1);       /* zero width: nothing */
  glColor3f(0.5f, 0.5f, 1); /* a rect under a rotation: a general quad */
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(20, 44, 0);
  glRotatef(30, 0, 0, 1);
  glRectf(-5, -3, 5, 3);
  return harness_finish(&h);
}
