/* An aspect-preserving reshape callback (the Red Book's idiom): the window
 * is resized by 'w' (wide) and 't' (tall) with glutReshapeWindow, and the
 * projection keeps the circle round. */
// conformance-class: filled
// glut-case: square 1
// glut-case: wide 2 w
// glut-case: tall 2 t
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(0, 0);
  for (int i = 0; i <= 40; ++i) {
    const float a = 6.2831853f * i / 40;
    glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.5f);
    glVertex2f(cosf(a), sinf(a));
  }
  glEnd();
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (w <= h)
    gluOrtho2D(-1.2, 1.2, -1.2 * h / w, 1.2 * h / w);
  else
    gluOrtho2D(-1.2 * w / h, 1.2 * w / h, -1.2, 1.2);
  glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'w') glutReshapeWindow(180, 90);
  if (key == 't') glutReshapeWindow(70, 140);
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(100, 100);
  glutCreateWindow("reshape");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
