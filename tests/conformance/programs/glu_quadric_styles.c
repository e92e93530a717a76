/* GLU quadric draw styles other than fill: GLU_LINE, GLU_SILHOUETTE and
 * GLU_POINT for the sphere, cylinder, disk and partial disk (including a
 * negative sweep and a zero-width ring), unlit with one colour per object,
 * against Mesa's GLU. Lines and points compare at the lines thresholds. */
// conformance-class: lines
// conformance-case: 128x96 line
// conformance-case: 128x96 silhouette
// conformance-case: 128x96 point
// conformance-case: 200x150 line
#include <GL/glu.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  GLenum style = GLU_LINE;
  if (harness_variant(&h, "silhouette")) style = GLU_SILHOUETTE;
  if (harness_variant(&h, "point")) style = GLU_POINT;
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(-4.0, 4.0, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);

  GLUquadric* q = gluNewQuadric();
  gluQuadricDrawStyle(q, style);

  glColor3f(1.0f, 0.8f, 0.2f);
  glPushMatrix();
  glTranslatef(-2.6f, 1.4f, 0.0f);
  glRotatef(-60.0f, 1, 0, 0);
  gluSphere(q, 1.1, 10, 6);
  glPopMatrix();

  glColor3f(0.3f, 1.0f, 0.4f);
  glPushMatrix();
  glTranslatef(0.0f, 0.6f, 0.0f);
  glRotatef(-70.0f, 1, 0, 0);
  glRotatef(20.0f, 0, 1, 0);
  gluCylinder(q, 0.9, 0.5, 1.8, 9, 3);
  glPopMatrix();

  glColor3f(0.4f, 0.6f, 1.0f);
  glPushMatrix();
  glTranslatef(2.6f, 1.4f, 0.0f);
  gluDisk(q, 0.3, 1.1, 10, 3);
  glPopMatrix();

  glColor3f(1.0f, 0.4f, 0.8f);
  glPushMatrix();
  glTranslatef(-2.2f, -1.6f, 0.0f);
  gluPartialDisk(q, 0.0, 1.1, 7, 2, 100.0, -200.0);
  glPopMatrix();

  glColor3f(0.9f, 0.9f, 0.9f);
  glPushMatrix();
  glTranslatef(0.4f, -1.8f, 0.0f);
  gluDisk(q, 0.9, 0.9, 12, 1); /* zero width: one circle */
  glPopMatrix();

  glColor3f(0.2f, 0.9f, 0.9f);
  glPushMatrix();
  glTranslatef(2.6f, -1.6f, 0.0f);
  glScalef(1.0f, 0.6f, 1.0f);
  gluPartialDisk(q, 0.5, 1.2, 6, 2, 0.0, 400.0); /* past a full turn: clamped */
  glPopMatrix();

  gluDeleteQuadric(q);
  return harness_finish(&h);
}
