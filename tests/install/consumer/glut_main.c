/* An unchanged GLUT program: it must build with
 * `cc prog.c $(pkg-config --cflags --libs candela-glut)` and, run without a
 * display, write what its window shows as PNG. */
#include <GL/glut.h>

static void display(void) {
  glClearColor(0, 0.5f, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 0);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glRasterPos2f(-0.9f, -0.9f); /* the font handles are data symbols of the library */
  glutBitmapCharacter(GLUT_BITMAP_8_BY_13, 'C');
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(32, 32);
  glutCreateWindow("consumer");
  glutDisplayFunc(display);
  glutMainLoop();
  return 1;
}
