/* Interpenetrating cubes and a sphere: 'd' toggles the depth test (the
 * painter's order then decides), 'r' reverses the depth function. */
// conformance-class: filled
// glut-case: depth 1
// glut-case: painter 2 d
// glut-case: greater 2 r
#include <GL/glu.h>
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glColor3f(0.9f, 0.3f, 0.3f);
  glPushMatrix();
  glRotatef(30, 1, 1, 0);
  glutSolidCube(1.4);
  glPopMatrix();
  glColor3f(0.3f, 0.9f, 0.3f);
  glPushMatrix();
  glTranslatef(0.6f, 0.3f, 0.2f);
  glRotatef(-20, 0, 1, 1);
  glutSolidCube(1.0);
  glPopMatrix();
  glColor3f(0.3f, 0.4f, 0.9f);
  glPushMatrix();
  glTranslatef(-0.5f, -0.4f, 0.4f);
  glutSolidSphere(0.6, 20, 14);
  glPopMatrix();
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'd') glDisable(GL_DEPTH_TEST);
  if (key == 'r') {
    glClearDepth(0.0);
    glDepthFunc(GL_GREATER);
  }
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(150, 150);
  glutCreateWindow("depth");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 0, 4.5, 0, 0, 0, 0, 1, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
