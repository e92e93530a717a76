/* A GLUT_MULTISAMPLE window: a white rectangle whose right edge, at
 * x = 10.4, cuts pixel column 10, so the column shows the fraction of its
 * samples left of the edge. Prints glutGet(GLUT_WINDOW_NUM_SAMPLES). With
 * the argument "string" the mode comes from glutInitDisplayString("rgb
 * samples=8") instead. */
#include <GL/glut.h>
#include <stdio.h>
#include <string.h>

static void display(void) {
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  glRectf(0, 0, 10.4f, 8);
  glFlush();
}

static void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  if (argc > 1 && strcmp(argv[1], "string") == 0)
    glutInitDisplayString("rgb samples=8");
  else
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_MULTISAMPLE);
  glutInitWindowSize(16, 8);
  glutCreateWindow("multisample");
  printf("samples %d\n", glutGet(GLUT_WINDOW_NUM_SAMPLES));
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 3; /* not reached */
}
