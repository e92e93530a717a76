/* The Red Book's lines.c: stippled lines of several patterns and factors,
 * wide lines, a stippled line strip, and a stippled line loop. */
// conformance-class: lines
// glut-case: lines 1
#include <GL/glu.h>
#include <GL/glut.h>

static void line(float x1, float y1, float x2, float y2) {
  glBegin(GL_LINES);
  glVertex2f(x1, y1);
  glVertex2f(x2, y2);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0101); /* dotted */
  line(50.0f, 125.0f, 150.0f, 125.0f);
  glLineStipple(1, 0x00FF); /* dashed */
  line(150.0f, 125.0f, 250.0f, 125.0f);
  glLineStipple(1, 0x1C47); /* dash-dot-dash */
  line(250.0f, 125.0f, 350.0f, 125.0f);
  glLineWidth(3.0f);
  glColor3f(1.0f, 0.6f, 0.2f);
  glLineStipple(1, 0x0101);
  line(50.0f, 100.0f, 150.0f, 100.0f);
  glLineStipple(1, 0x00FF);
  line(150.0f, 100.0f, 250.0f, 100.0f);
  glLineStipple(1, 0x1C47);
  line(250.0f, 100.0f, 350.0f, 100.0f);
  glLineWidth(1.0f);
  glColor3f(0.3f, 0.9f, 1.0f);
  glLineStipple(1, 0x1C47);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 7; i++) glVertex2f(50.0f + ((GLfloat)i * 50.0f), 75.0f);
  glEnd();
  for (int i = 0; i < 6; i++)
    line(50.0f + ((GLfloat)i * 50.0f), 50.0f, 50.0f + ((GLfloat)(i + 1) * 50.0f), 50.0f);
  glLineStipple(5, 0x1C47);
  line(50.0f, 25.0f, 350.0f, 25.0f);
  glLineStipple(2, 0x3F07);
  glBegin(GL_LINE_LOOP);
  glVertex2f(30, 10), glVertex2f(370, 10), glVertex2f(370, 140), glVertex2f(30, 140);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(400, 150);
  glutCreateWindow("lines");
  glClearColor(0, 0, 0, 0);
  glShadeModel(GL_FLAT);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
