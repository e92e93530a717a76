/* State switched from the keyboard, as course assignments do: 'l' toggles
 * lighting, 'f' flat / smooth shading, 'c' back-face culling, 'n'
 * GL_NORMALIZE under a squashing scale; the torus and icosahedron show
 * each change. */
// conformance-class: filled
// glut-case: lit 1
// glut-case: flat 2 f
// glut-case: unlit 3 l,c
// glut-case: normalized 4 n,f,c
#include <GL/glu.h>
#include <GL/glut.h>

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushMatrix();
  glTranslatef(-0.9f, 0, 0);
  glRotatef(60, 1, 0, 0);
  glScalef(1.0f, 1.0f, 0.5f);
  glutSolidTorus(0.25, 0.55, 12, 24);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.0f, 0, 0);
  glRotatef(20, 0, 1, 1);
  glScalef(0.6f, 0.6f, 0.6f);
  glutSolidIcosahedron();
  glPopMatrix();
  glutSwapBuffers();
}

static void toggle(GLenum cap) {
  if (glIsEnabled(cap))
    glDisable(cap);
  else
    glEnable(cap);
}

static void keyboard(unsigned char key, int x, int y) {
  GLint model;
  switch (key) {
    case 'l':
      toggle(GL_LIGHTING);
      break;
    case 'c':
      toggle(GL_CULL_FACE);
      break;
    case 'n':
      toggle(GL_NORMALIZE);
      break;
    case 'f':
      glGetIntegerv(GL_SHADE_MODEL, &model);
      glShadeModel(model == GL_FLAT ? GL_SMOOTH : GL_FLAT);
      break;
  }
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 100);
  glutCreateWindow("keyboard state");
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2, 2, -1, 1, -3, 3);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.4f, 0.8f, 0.6f);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
