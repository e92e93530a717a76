/* Every GLUT object, solid in the top rows and wire below, lit by one
 * directional light, one viewport each. */
// conformance-class: filled
// glut-case: all 1
#include <GL/freeglut.h>

static void sphere(int wire) {
  (wire ? glutWireSphere : glutSolidSphere)(0.8, 16, 12);
}
static void cube(int wire) {
  (wire ? glutWireCube : glutSolidCube)(1.1);
}
static void cone(int wire) {
  glTranslatef(0, 0, -0.6f);
  (wire ? glutWireCone : glutSolidCone)(0.7, 1.3, 14, 4);
}
static void torus(int wire) {
  (wire ? glutWireTorus : glutSolidTorus)(0.25, 0.6, 10, 20);
}
static void cylinder(int wire) {
  glTranslatef(0, 0, -0.6f);
  (wire ? glutWireCylinder : glutSolidCylinder)(0.5, 1.2, 14, 3);
}
static void teapot(int wire) {
  glRotatef(-30, 0, 0, 1); /* GLUT's teapot stands along y: show its side */
  glRotatef(75, 1, 0, 0);
  (wire ? glutWireTeapot : glutSolidTeapot)(0.6);
}
static void tetrahedron(int wire) {
  glScalef(0.8f, 0.8f, 0.8f);
  (wire ? glutWireTetrahedron : glutSolidTetrahedron)();
}
static void octahedron(int wire) {
  glScalef(0.8f, 0.8f, 0.8f);
  (wire ? glutWireOctahedron : glutSolidOctahedron)();
}
static void icosahedron(int wire) {
  glScalef(0.8f, 0.8f, 0.8f);
  (wire ? glutWireIcosahedron : glutSolidIcosahedron)();
}
static void dodecahedron(int wire) {
  glScalef(0.45f, 0.45f, 0.45f);
  (wire ? glutWireDodecahedron : glutSolidDodecahedron)();
}
static void rhombic(int wire) {
  glScalef(0.8f, 0.8f, 0.8f);
  (wire ? glutWireRhombicDodecahedron : glutSolidRhombicDodecahedron)();
}
static void sponge(int wire) {
  double offset[3] = {0, 0, 0};
  (wire ? glutWireSierpinskiSponge : glutSolidSierpinskiSponge)(2, offset, 0.9);
}

static void (*const shapes[])(int) = {sphere,      cube,         cone,        torus,
                                      cylinder,    teapot,       tetrahedron, octahedron,
                                      icosahedron, dodecahedron, rhombic,     sponge};
enum { kShapes = sizeof shapes / sizeof shapes[0] };

static void display(void) {
  const int cell_w = glutGet(GLUT_WINDOW_WIDTH) / 6, cell_h = glutGet(GLUT_WINDOW_HEIGHT) / 4;
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  for (int k = 0; k < 2 * kShapes; ++k) {
    const int wire = k >= kShapes, index = k % kShapes;
    glViewport((index % 6) * cell_w, (3 - (index / 6 + 2 * wire)) * cell_h, cell_w, cell_h);
    glPushMatrix();
    glRotatef(-60, 1, 0, 0);
    glRotatef(30, 0, 0, 1);
    if (wire) glDisable(GL_LIGHTING);
    shapes[index](wire);
    glEnable(GL_LIGHTING);
    glPopMatrix();
  }
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  static const GLfloat light[4] = {1, 1, 2, 0};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(480, 320);
  glutCreateWindow("shapes");
  glutDisplayFunc(display);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.1, 1.1, -1.1, 1.1, -3, 3);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glColor3f(0.9f, 0.6f, 0.3f);
  glutMainLoop();
  return 3;
}
