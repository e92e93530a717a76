/* glLoadMatrix{f,d}, glMultMatrix{f,d}, glLoadTransposeMatrix{f,d},
 * glMultTransposeMatrix{f,d}, glLoadIdentity, on the modelview and projection
 * stacks: a shear, a projective matrix (w != 1), and the transpose variants
 * must give the same picture as the column-major ones. */
// conformance-class: filled
// conformance-case: 64x64 load
// conformance-case: 64x64 transpose
// conformance-case: 100x80 mult
// conformance-case: 100x80 projective
#include "harness.h"

static void quad(void) {
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0), glVertex2f(-0.5f, -0.5f);
  glColor3f(0, 1, 0), glVertex2f(0.5f, -0.5f);
  glColor3f(0, 0, 1), glVertex2f(0.5f, 0.5f);
  glColor3f(1, 1, 1), glVertex2f(-0.5f, 0.5f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  /* column-major shear + translation, and its row-major transpose */
  static const GLfloat shear[16] = {0.8f, 0.2f, 0, 0, 0.5f, 0.7f,  0, 0,
                                    0,    0,    1, 0, 0.1f, -0.2f, 0, 1};
  GLfloat shear_t[16];
  GLdouble shear_d[16], shear_td[16];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      shear_t[r * 4 + c] = shear[c * 4 + r];
      shear_d[r * 4 + c] = shear[r * 4 + c];
      shear_td[r * 4 + c] = shear[c * 4 + r];
    }
  glMatrixMode(GL_MODELVIEW);
  if (harness_variant(&h, "load")) {
    glLoadMatrixf(shear);
    quad();
    glLoadMatrixd(shear_d);
    glScalef(0.3f, 0.3f, 1);
    quad();
  } else if (harness_variant(&h, "transpose")) {
    glLoadTransposeMatrixf(shear_t);
    quad();
    glLoadIdentity();
    glMultTransposeMatrixd(shear_td);
    glScalef(0.3f, 0.3f, 1);
    quad();
  } else if (harness_variant(&h, "mult")) {
    glRotatef(20, 0, 0, 1);
    glMultMatrixf(shear);
    quad();
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0);
    glMultMatrixd(shear_d);
    glMultTransposeMatrixf(shear_t);
    glScalef(0.4f, 0.4f, 1);
    quad();
  } else {
    /* projective: w grows with x, so the quad tapers */
    static const GLdouble p[16] = {1, 0, 0, 0.6, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1.3};
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(p);
    glMatrixMode(GL_MODELVIEW);
    glScalef(1.6f, 1.6f, 1);
    quad();
  }
  return harness_finish(&h);
}
