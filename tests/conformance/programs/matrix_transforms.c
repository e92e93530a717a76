/* glTranslate/glRotate/glScale in f and d, composed in both orders (matrix
 * order matters), rotation about an arbitrary (unnormalised) axis, negative
 * and non-uniform scale (which flips the winding), under an ortho and a
 * perspective projection. */
// conformance-class: filled
// conformance-case: 64x64 ortho
// conformance-case: 128x128 ortho
// conformance-case: 128x96 perspective
// conformance-case: 96x128 perspective
#include "harness.h"

static void arrow(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex3f(-0.2f, -0.1f, 0);
  glColor3f(0, 1, 0), glVertex3f(0.2f, -0.1f, 0);
  glColor3f(0, 0, 1), glVertex3f(0, 0.3f, 0);
  glColor3f(1, 1, 1), glVertex3f(-0.05f, -0.1f, 0);
  glColor3f(1, 1, 1), glVertex3f(0.05f, -0.1f, 0);
  glColor3f(1, 0, 1), glVertex3f(0, -0.3f, 0.1f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  if (harness_variant(&h, "perspective")) {
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -2.2f);
    glRotatef(25, 1, 0, 0);
  } else {
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  glPushMatrix();
  glTranslatef(-0.6f, 0.6f, 0);
  glRotatef(45, 0, 0, 1);
  arrow();
  glPopMatrix();
  glPushMatrix();
  glRotated(45, 0, 0, 1);
  glTranslated(-0.6, 0.6, 0); /* the other order: elsewhere */
  arrow();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.55f, -0.5f, 0);
  glRotatef(70, 1, 2, 3); /* unnormalised axis */
  glScalef(1.5f, 1.5f, 1.5f);
  arrow();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-0.5f, -0.5f, 0);
  glScaled(-1.2, 0.8, 1); /* mirror: clockwise now */
  arrow();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(-400, 0, 0, 1); /* angles beyond a turn */
  glScalef(1, -2, 1);
  arrow();
  glPopMatrix();
  return harness_finish(&h);
}
