/* The sphere approximated by recursive subdivision of a tetrahedron, the
 * textbook divide-triangle program: 'f' switches to flat shading with face
 * normals, 's' back to smooth with vertex normals, '+' / '-' change the
 * subdivision level. */
// conformance-class: filled
// glut-case: smooth 1
// glut-case: flat 2 f,+
// glut-case: coarse 3 f,-,-
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>

static int level = 3, flat = 0;

static void normalize(float v[3]) {
  float d = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  v[0] /= d, v[1] /= d, v[2] /= d;
}

static void triangle(const float* a, const float* b, const float* c) {
  if (flat) {
    float u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    float v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    float n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    normalize(n);
    glNormal3fv(n);
  }
  glBegin(GL_TRIANGLES);
  if (!flat) glNormal3fv(a);
  glVertex3fv(a);
  if (!flat) glNormal3fv(b);
  glVertex3fv(b);
  if (!flat) glNormal3fv(c);
  glVertex3fv(c);
  glEnd();
}

static void divide(const float* a, const float* b, const float* c, int depth) {
  if (depth <= 0) {
    triangle(a, b, c);
    return;
  }
  float ab[3], bc[3], ca[3];
  for (int i = 0; i < 3; ++i) {
    ab[i] = a[i] + b[i], bc[i] = b[i] + c[i], ca[i] = c[i] + a[i];
  }
  normalize(ab), normalize(bc), normalize(ca);
  divide(a, ab, ca, depth - 1);
  divide(b, bc, ab, depth - 1);
  divide(c, ca, bc, depth - 1);
  divide(ab, bc, ca, depth - 1);
}

static void display(void) {
  static const float v[4][3] = {{0.0f, 0.0f, 1.0f},
                                {0.0f, 0.942809f, -0.333333f},
                                {-0.816497f, -0.471405f, -0.333333f},
                                {0.816497f, -0.471405f, -0.333333f}};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
  divide(v[0], v[1], v[2], level);
  divide(v[3], v[2], v[1], level);
  divide(v[0], v[3], v[1], level);
  divide(v[0], v[2], v[3], level);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  if (key == 'f') flat = 1;
  if (key == 's') flat = 0;
  if (key == '+') ++level;
  if (key == '-' && level > 0) --level;
  glutPostRedisplay();
  (void)x, (void)y;
}

int main(int argc, char** argv) {
  static const GLfloat diffuse[] = {0.2f, 0.6f, 0.9f, 1}, specular[] = {1, 1, 1, 1};
  static const GLfloat position[] = {2, 2, 3, 0};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(150, 150);
  glutCreateWindow("sphere");
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.3, 1.3, -1.3, 1.3, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(-30, 1, 0, 0);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 60);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
