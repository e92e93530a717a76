/* The smallest GLUT program: a single-buffered window that clears to blue
 * and draws a red square in its middle, finished with glFlush. */
#include <GL/glu.h>
#include <GL/glut.h>

static void display(void) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glFlush();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
  glutInitWindowSize(64, 48);
  glutCreateWindow("triangle");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 3; /* not reached: the loop exits 0 after the last frame */
}
