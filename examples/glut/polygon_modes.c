/* glPolygonMode on GLUT solids: front faces filled, back faces outlined,
 * culling toggled by 'c', the modes swapped by 'm'. Unlit colours so the
 * outlines compare at the lines thresholds. */
// conformance-class: lines
// glut-case: fill_line 1
// glut-case: swapped 2 m,c
#include <GL/glu.h>
#include <GL/glut.h>

static int swapped = 0, cull = 0;

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT, swapped ? GL_LINE : GL_FILL);
  glPolygonMode(GL_BACK, swapped ? GL_FILL : GL_LINE);
  if (cull)
    glEnable(GL_CULL_FACE);
  else
    glDisable(GL_CULL_FACE);
  glPushMatrix();
  glTranslatef(-1.2f, 0, 0);
  glRotatef(35, 1, 1, 0);
  glColor3f(0.9f, 0.4f, 0.2f);
  glutSolidCube(1.2);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.2f, 0, 0);
  glRotatef(-50, 1, 0, 0);
  glColor3f(0.3f, 0.8f, 0.4f);
  glutSolidCone(0.7, 1.2, 9, 2);
  glPopMatrix();
  glFlush();
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'm') swapped = !swapped;
  if (key == 'c') cull = !cull;
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(200, 100);
  glutCreateWindow("polygon modes");
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2.4, 2.4, -1.2, 1.2, -5, 5);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
