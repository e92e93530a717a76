/* A 64x64 window cleared to blue with a 16x16 sub-window at (8, 8) from its
 * top-left cleared to red, resized to 80x40 by the first frame's display:
 * the last frame shows the new size with the sub-window composited. */
#include <GL/glut.h>

static int main_window;
static int frames = 0;

static void display_main(void) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  if (frames++ == 0) glutReshapeWindow(80, 40);
}

static void display_sub(void) {
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitWindowSize(64, 64);
  main_window = glutCreateWindow("subwindow");
  glutDisplayFunc(display_main);
  glutCreateSubWindow(main_window, 8, 8, 16, 16);
  glutDisplayFunc(display_sub);
  glutMainLoop();
  return 3;
}
