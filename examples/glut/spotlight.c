/* A spotlight sweeping over a tessellated floor and a sphere: a 50 ms timer
 * turns the spot; the cutoff edge and exponent fall-off show on the grid. */
// conformance-class: filled
// glut-case: start 1
// glut-case: swept 20
#include <GL/glu.h>
#include <GL/glut.h>

static float angle = 0.0f;

static void tick(int value) {
  angle += 6.0f;
  glutPostRedisplay();
  glutTimerFunc(50, tick, value);
}

static void display(void) {
  const GLfloat position[] = {0, 3, 0, 1};
  GLfloat direction[] = {0.8f, -1, 0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(angle, 0, 1, 0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
  glPopMatrix();
  glNormal3f(0, 1, 0);
  for (int i = -10; i < 10; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = -10; j <= 10; ++j) {
      glVertex3f(i * 0.3f, 0, j * 0.3f);
      glVertex3f((i + 1) * 0.3f, 0, j * 0.3f);
    }
    glEnd();
  }
  glPushMatrix();
  glTranslatef(0.8f, 0.5f, 0.3f);
  glutSolidSphere(0.5, 24, 16);
  glPopMatrix();
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  static const GLfloat white[] = {1, 1, 1, 1}, dim[] = {0.05f, 0.05f, 0.05f, 1};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 150);
  glutCreateWindow("spotlight");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(45, 200.0 / 150.0, 0.5, 30);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 4, 6, 0, 0, 0, 0, 1, 0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, dim);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8.0f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutTimerFunc(50, tick, 0);
  glutMainLoop();
  return 0;
}
