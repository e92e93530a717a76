/* The Red Book's planet.c: a sun and a planet with a moon, the planet's
 * day and year advanced by keys 'd' and 'y'; the hierarchy is built with
 * glPushMatrix / glPopMatrix. Lit, the sun emissive. */
// conformance-class: filled
// glut-case: start 1
// glut-case: later 6 y,y,d,y,d,d
#include <GL/glu.h>
#include <GL/glut.h>

static int year = 0, day = 0;

static void display(void) {
  static const GLfloat glow[] = {1, 0.8f, 0.2f, 1}, none[] = {0, 0, 0, 1};
  static const GLfloat sun_light[] = {0, 0, 0, 1};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, sun_light);
  glPushMatrix();
  glMaterialfv(GL_FRONT, GL_EMISSION, glow);
  glutSolidSphere(1.0, 20, 16);
  glMaterialfv(GL_FRONT, GL_EMISSION, none);
  glRotatef((GLfloat)year, 0.0f, 1.0f, 0.0f);
  glTranslatef(2.2f, 0.0f, 0.0f);
  glRotatef((GLfloat)day, 0.0f, 1.0f, 0.0f);
  glutSolidSphere(0.3, 16, 12);
  glPushMatrix();
  glRotatef((GLfloat)day * 2, 0.0f, 1.0f, 0.0f);
  glTranslatef(0.55f, 0.0f, 0.0f);
  glutSolidSphere(0.1, 10, 8);
  glPopMatrix();
  glPopMatrix();
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'd') day = (day + 40) % 360;
  if (key == 'y') year = (year + 25) % 360;
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 140);
  glutCreateWindow("planets");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(60.0, 200.0 / 140.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.3f, 0.5f, 1.0f);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
