/* A window created before glutInit: GLUT's own error. */
#include <GL/glut.h>

int main(void) {
  glutCreateWindow("too early");
  return 3;
}
