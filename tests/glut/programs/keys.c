/* Scripted input: 'r' and 'g' set the clear colour, the UP arrow (special
 * callback) sets blue, a shifted key sets white when glutGetModifiers sees
 * SHIFT, 'q' leaves the main loop early and ESC exits with status 7. */
#include <GL/freeglut.h>
#include <stdlib.h>

static float colour[3] = {0, 0, 0};

static void set(float r, float g, float b) {
  colour[0] = r, colour[1] = g, colour[2] = b;
  glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'r') set(1, 0, 0);
  if (key == 'g') set(0, 1, 0);
  if (key == 'A' && glutGetModifiers() == GLUT_ACTIVE_SHIFT) set(1, 1, 1);
  if (key == 'q') glutLeaveMainLoop();
  if (key == 27) exit(7);
  (void)x, (void)y;
}

static void special(int key, int x, int y) {
  if (key == GLUT_KEY_UP) set(0, 0, 1);
  (void)x, (void)y;
}

static void display(void) {
  glClearColor(colour[0], colour[1], colour[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
  glutInitWindowSize(8, 8);
  glutCreateWindow("keys");
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMainLoop();
  return 5; /* after glutLeaveMainLoop */
}
