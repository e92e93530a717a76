/* The Utah teapot under two coloured lights with a brass material, the
 * teapot turned by the arrow keys (special callback). */
// conformance-class: filled
// glut-case: front 1
// glut-case: turned 3 LEFT,LEFT,UP
#include <GL/glu.h>
#include <GL/glut.h>

static float yaw = 20.0f, pitch = 15.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glRotatef(pitch, 1, 0, 0);
  glRotatef(yaw, 0, 1, 0);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glutSwapBuffers();
}

static void special(int key, int x, int y) {
  if (key == GLUT_KEY_LEFT) yaw -= 25.0f;
  if (key == GLUT_KEY_RIGHT) yaw += 25.0f;
  if (key == GLUT_KEY_UP) pitch += 20.0f;
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0.33f, 0.22f, 0.03f, 1}, diffuse[] = {0.78f, 0.57f, 0.11f, 1};
  static const GLfloat specular[] = {0.99f, 0.91f, 0.81f, 1};
  static const GLfloat warm[] = {1, 0.9f, 0.8f, 1}, cool[] = {0.3f, 0.4f, 0.9f, 1};
  static const GLfloat p0[] = {-2, 3, 4, 0}, p1[] = {3, -1, 2, 1};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 150);
  glutCreateWindow("teapot");
  glMatrixMode(GL_PROJECTION);
  gluPerspective(35.0, 200.0 / 150.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 1, 7, 0, 0, 0, 0, 1, 0);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 27.9f);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
  glLightfv(GL_LIGHT0, GL_POSITION, p0);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
  glLightfv(GL_LIGHT1, GL_SPECULAR, cool);
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutSpecialFunc(special);
  glutMainLoop();
  return 0;
}
