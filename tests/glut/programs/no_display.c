/* A program that never registers a display callback: GLUT refuses to run. */
#include <GL/glut.h>

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutCreateWindow("no display");
  glutMainLoop();
  return 3;
}
