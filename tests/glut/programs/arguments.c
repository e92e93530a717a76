/* glutInit removes GLUT's own flags and applies -geometry; the program
 * prints what it is left with, then renders one frame of the window size. */
#include <GL/glut.h>
#include <stdio.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  printf("argc=%d", argc);
  for (int i = 1; i < argc; ++i) printf(" %s", argv[i]);
  printf(" size=%dx%d\n", glutGet(GLUT_INIT_WINDOW_WIDTH), glutGet(GLUT_INIT_WINDOW_HEIGHT));
  fflush(stdout);
  glutCreateWindow("arguments");
  glutDisplayFunc(display);
  glutMainLoop();
  return 3;
}
