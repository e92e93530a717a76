/* The Red Book's material.c: a grid of spheres with no / dull / shiny
 * specular reflection, no / ambient / coloured ambient, and emission. */
// conformance-class: filled
// glut-case: grid 1
#include <GL/glut.h>

static void sphere_at(float x, float y, const GLfloat* ambient, const GLfloat* diffuse,
                      const GLfloat* specular, float shininess, const GLfloat* emission) {
  glPushMatrix();
  glTranslatef(x, y, 0);
  glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, shininess);
  glMaterialfv(GL_FRONT, GL_EMISSION, emission);
  glutSolidSphere(1.0, 16, 16);
  glPopMatrix();
}

static void display(void) {
  static const GLfloat none[] = {0, 0, 0, 1}, ambient[] = {0.7f, 0.7f, 0.7f, 1};
  static const GLfloat coloured[] = {0.8f, 0.8f, 0.2f, 1}, diffuse[] = {0.1f, 0.5f, 0.8f, 1};
  static const GLfloat specular[] = {1, 1, 1, 1}, emission[] = {0.3f, 0.2f, 0.2f, 0};
  const GLfloat* ambients[3] = {none, ambient, coloured};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int row = 0; row < 3; ++row) {
    const float y = 3.0f - row * 3.0f;
    sphere_at(-3.75f, y, ambients[row], diffuse, none, 0, none);
    sphere_at(-1.25f, y, ambients[row], diffuse, specular, 5, none);
    sphere_at(1.25f, y, ambients[row], diffuse, specular, 100, none);
    sphere_at(3.75f, y, ambients[row], diffuse, none, 0, emission);
  }
  glFlush();
}

int main(int argc, char** argv) {
  static const GLfloat ambient[] = {0, 0, 0, 1}, diffuse[] = {1, 1, 1, 1};
  static const GLfloat position[] = {0, 3, 2, 0}, model_ambient[] = {0.4f, 0.4f, 0.4f, 1};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 180);
  glutCreateWindow("material");
  glClearColor(0, 0.1f, 0.1f, 0);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-6.0, 6.0, -6.0 * 180 / 240, 6.0 * 180 / 240, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
