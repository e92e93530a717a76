/* Primitives with vertices behind the eye (w < 0 after a perspective
 * projection): a triangle with one, then two vertices behind the viewer, a
 * quad wrapping around the eye, and a triangle entirely behind (nothing).
 * The clipper must keep only the part in front; no projection through w=0. */
// conformance-class: filled
// conformance-case: 64x64 one
// conformance-case: 64x64 two
// conformance-case: 128x96 around
// conformance-case: 64x64 behind
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 100);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_TRIANGLES);
  if (harness_variant(&h, "one")) {
    glColor3f(1, 0, 0), glVertex3f(-1, -1, -3);
    glColor3f(0, 1, 0), glVertex3f(1, -0.5f, -3);
    glColor3f(0, 0, 1), glVertex3f(0.2f, 1, 4); /* behind the eye */
  } else if (harness_variant(&h, "two")) {
    glColor3f(1, 0, 0), glVertex3f(-1, -1, -3);
    glColor3f(0, 1, 0), glVertex3f(1, -0.5f, 2);
    glColor3f(0, 0, 1), glVertex3f(0.2f, 1, 4);
  } else if (harness_variant(&h, "behind")) {
    glColor3f(1, 0, 0), glVertex3f(-1, -1, 3);
    glColor3f(0, 1, 0), glVertex3f(1, -0.5f, 3);
    glColor3f(0, 0, 1), glVertex3f(0.2f, 1, 4);
  } else {
    glEnd();
    glBegin(GL_QUADS); /* a floor under the eye, from behind to ahead */
    glColor3f(1, 0, 0), glVertex3f(-2, -0.5f, 5);
    glColor3f(0, 1, 0), glVertex3f(2, -0.5f, 5);
    glColor3f(0, 0, 1), glVertex3f(2, -0.5f, -20);
    glColor3f(1, 1, 0), glVertex3f(-2, -0.5f, -20);
    glColor3f(1, 0, 1), glVertex3f(-0.3f, 3, 2); /* a wall through the eye plane */
    glColor3f(0, 1, 1), glVertex3f(-0.3f, 3, -8);
    glColor3f(1, 1, 1), glVertex3f(-0.3f, -3, -8);
    glColor3f(0.5f, 0.5f, 0.5f), glVertex3f(-0.3f, -3, 2);
  }
  glEnd();
  return harness_finish(&h);
}
