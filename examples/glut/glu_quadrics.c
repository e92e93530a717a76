/* GLU quadrics in a GLUT program: a lit sphere, cylinder, disk and partial
 * disk, as a program mixing GLU and GLUT draws them. */
// conformance-class: filled
// glut-case: fill 1
#include <GL/glu.h>
#include <GL/glut.h>

static GLUquadric* quadric;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-1.6f, 0.8f, 0);
  gluSphere(quadric, 0.7, 20, 14);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.6f, 0.4f, 0);
  glRotatef(-70, 1, 0, 0);
  gluCylinder(quadric, 0.5, 0.2, 1.2, 16, 4);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(-1.4f, -1.0f, 0);
  glRotatef(-40, 1, 0, 0);
  gluDisk(quadric, 0.2, 0.7, 20, 3);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.4f, -1.0f, 0);
  gluPartialDisk(quadric, 0.0, 0.7, 16, 2, 45, 270);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 160);
  glutCreateWindow("quadrics");
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2.5, 2.5, -2, 2, -5, 5);
  glMatrixMode(GL_MODELVIEW);
  quadric = gluNewQuadric();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.9f, 0.7f, 0.4f);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
