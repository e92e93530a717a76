/* The Red Book's clip.c: a sphere cut by two user clip planes (y < 0 and
 * x < 0 removed), here solid and lit so the cut faces show the inside with
 * two-sided lighting. */
// conformance-class: filled
// glut-case: clipped 1
#include <GL/glu.h>
#include <GL/glut.h>

static void display(void) {
  static const GLdouble eqn[4] = {0.0, 1.0, 0.0, 0.0}, eqn2[4] = {1.0, 0.0, 0.0, 0.0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glClipPlane(GL_CLIP_PLANE0, eqn);
  glEnable(GL_CLIP_PLANE0);
  glClipPlane(GL_CLIP_PLANE1, eqn2);
  glEnable(GL_CLIP_PLANE1);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 0.0f, 1.0f);
  glutSolidSphere(1.0, 24, 16);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  static const GLfloat back[] = {0.9f, 0.2f, 0.2f, 1};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(150, 150);
  glutCreateWindow("clip");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
