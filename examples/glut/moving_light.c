/* The Red Book's movelight idea: a positional light orbits a torus, moved
 * by the idle callback each frame; the light's position is set under a
 * rotation of the modelview matrix. */
// conformance-class: filled
// glut-case: first 1
// glut-case: orbit 30
#include <GL/glu.h>
#include <GL/glut.h>

static int spin = 0;

static void idle(void) {
  spin = (spin + 7) % 360;
  glutPostRedisplay();
}

static void display(void) {
  const GLfloat position[] = {0, 0, 1.5f, 1};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  glPushMatrix();
  glRotated(spin, 1, 0.3, 0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glPopMatrix();
  glutSolidTorus(0.275, 0.85, 16, 32);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(160, 160);
  glutCreateWindow("movelight");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
