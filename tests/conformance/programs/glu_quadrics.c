/* GLU quadrics, filled and lit: spheres, cylinders, cones, disks and partial
 * disks drawn by gluSphere/gluCylinder/gluDisk/gluPartialDisk under
 * gluPerspective + gluLookAt, against Mesa's GLU. Pixel agreement needs the
 * same vertices in the same order with the same normals: flat shading takes
 * the provoking vertex's normal, and quad strips split along the diagonal
 * the order implies. Variants: smooth (GLU_SMOOTH, GL_SMOOTH), flat
 * (GLU_FLAT, GL_FLAT), inside (GLU_INSIDE, seen through cut-away caps with
 * two-sided lighting), textured (texture coordinates on: the sphere's caps
 * become bands), none (GLU_NONE normals: the current normal stays). */
// conformance-class: filled
// conformance-case: 96x96 smooth
// conformance-case: 160x120 smooth
// conformance-case: 160x120 flat
// conformance-case: 160x120 inside
// conformance-case: 160x120 textured
// conformance-case: 128x96 none
// conformance-case: 256x192 flat
#include <GL/glu.h>

#include "harness.h"

static void light_scene(void) {
  static const GLfloat position[4] = {2.0f, 3.0f, 4.0f, 0.0f};
  static const GLfloat white[4] = {1, 1, 1, 1};
  static const GLfloat front[4] = {0.8f, 0.5f, 0.2f, 1};
  static const GLfloat back[4] = {0.2f, 0.6f, 0.9f, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  const int flat = harness_variant(&h, "flat"), inside = harness_variant(&h, "inside");
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, (double)h.width / h.height, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.5, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  light_scene();
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  if (inside) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

  GLUquadric* q = gluNewQuadric();
  gluQuadricNormals(q, flat ? GLU_FLAT : harness_variant(&h, "none") ? GLU_NONE : GLU_SMOOTH);
  if (inside) gluQuadricOrientation(q, GLU_INSIDE);
  if (harness_variant(&h, "textured")) gluQuadricTexture(q, GL_TRUE);
  glNormal3f(0.0f, 0.6f, 0.8f); /* what GLU_NONE leaves in place */

  glPushMatrix();
  glTranslatef(-2.2f, 1.1f, 0.0f);
  glRotatef(-70.0f, 1, 0, 0);
  gluSphere(q, 1.0, 14, 9);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.2f, 0.9f, 0.0f);
  glRotatef(-60.0f, 1, 0, 0);
  glRotatef(25.0f, 0, 1, 0);
  gluCylinder(q, 0.7, 0.4, 1.6, 11, 3);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(2.3f, 0.8f, 0.0f);
  glRotatef(-80.0f, 1, 0, 0);
  gluCylinder(q, 0.8, 0.0, 1.7, 16, 2); /* a cone */
  glPopMatrix();

  glPushMatrix();
  glTranslatef(-1.8f, -1.4f, 0.0f);
  glRotatef(-35.0f, 1, 0, 0);
  gluDisk(q, 0.0, 1.0, 12, 3);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.4f, -1.5f, 0.0f);
  glRotatef(-45.0f, 1, 0, 0);
  gluDisk(q, 0.4, 1.0, 20, 2);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(2.4f, -1.4f, 0.0f);
  glRotatef(-30.0f, 1, 0, 0);
  gluPartialDisk(q, 0.2, 1.0, 9, 2, 30.0, 250.0);
  glPopMatrix();

  gluDeleteQuadric(q);
  return harness_finish(&h);
}
