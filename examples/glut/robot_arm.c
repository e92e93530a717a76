/* The Red Book's robot arm: a shoulder and an elbow built with the matrix
 * stack (glPushMatrix / glPopMatrix around scaled cubes), bent by keys
 * 's' / 'S' (shoulder) and 'e' / 'E' (elbow). Lit solid cubes. */
// conformance-class: filled
// glut-case: rest 1
// glut-case: bent 5 s,s,e,e,E
#include <GL/glu.h>
#include <GL/glut.h>

static int shoulder = 0, elbow = 0;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)shoulder, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glScalef(2.0f, 0.4f, 1.0f);
  glutSolidCube(1.0);
  glPopMatrix();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glRotatef((GLfloat)elbow, 0.0f, 0.0f, 1.0f);
  glTranslatef(1.0f, 0.0f, 0.0f);
  glPushMatrix();
  glScalef(2.0f, 0.4f, 1.0f);
  glutSolidCube(1.0);
  glPopMatrix();
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(65.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 's') shoulder = (shoulder + 15) % 360;
  if (key == 'S') shoulder = (shoulder - 15) % 360;
  if (key == 'e') elbow = (elbow + 25) % 360;
  if (key == 'E') elbow = (elbow - 10) % 360;
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 150);
  glutCreateWindow("robot");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE); /* the cubes are scaled */
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.8f, 0.5f, 0.3f);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
