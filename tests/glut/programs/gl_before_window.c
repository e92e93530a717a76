/* A common mistake: GL state set before glutCreateWindow, when there is no
 * context yet. GLUT says so once and the program goes on: the clear colour
 * set too early is lost (the window is cleared black), the one set after
 * creation applies to the left half. */
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, glutGet(GLUT_WINDOW_WIDTH) / 2, glutGet(GLUT_WINDOW_HEIGHT));
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(16, 8);
  glClearColor(1, 0, 0, 1); /* no window yet: ignored */
  glClear(GL_COLOR_BUFFER_BIT);
  glutCreateWindow("gl_before_window");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
