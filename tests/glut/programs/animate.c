/* A double-buffered animation driven by a 100 ms timer: each tick advances
 * a counter and posts a redisplay. The clear colour encodes the counter
 * (red = 20 per tick) and the simulated clock (green = elapsed ms / 10), so
 * the frames show when timers ran. */
#include <GL/glut.h>

static int ticks = 0;

static void tick(int value) {
  ticks += value;
  glutPostRedisplay();
  glutTimerFunc(100, tick, value);
}

static void display(void) {
  glClearColor(ticks * 20 / 255.0f, glutGet(GLUT_ELAPSED_TIME) / 10 / 255.0f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(20, 10);
  glutCreateWindow("animate");
  glutDisplayFunc(display);
  glutTimerFunc(100, tick, 1);
  glutMainLoop();
  return 3;
}
