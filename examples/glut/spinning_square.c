/* The Red Book's double.c: a square spun by the idle callback in a
 * double-buffered window; flat shading with per-vertex colours. */
// conformance-class: filled
// glut-case: first 1
// glut-case: spun 12
#include <GL/glu.h>
#include <GL/glut.h>

static GLfloat spin = 0.0f;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPushMatrix();
  glRotatef(spin, 0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0), glVertex2f(-25.0f, -25.0f);
  glColor3f(0, 1, 0), glVertex2f(25.0f, -25.0f);
  glColor3f(0, 0, 1), glVertex2f(25.0f, 25.0f);
  glColor3f(1, 1, 1), glVertex2f(-25.0f, 25.0f);
  glEnd();
  glPopMatrix();
  glutSwapBuffers();
}

static void idle(void) {
  spin += 7.5f;
  if (spin > 360.0f) spin -= 360.0f;
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-50.0, 50.0, -50.0, 50.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(120, 120);
  glutCreateWindow("double");
  glClearColor(0, 0, 0, 0);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutIdleFunc(idle);
  glutMainLoop();
  return 0;
}
