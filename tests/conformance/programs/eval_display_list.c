/* Evaluators in display lists (spec 1.5 §5.4): glMap2f compiled copies its
 * control points then, so changing the caller's array afterwards changes
 * nothing ("copy"); glMapGrid2 and glEvalMesh2 compiled and run under other
 * grids and transforms, the mesh using the grid current at execution
 * ("mesh"); glEvalCoord1 and glEvalPoint1 compiled between glBegin and
 * glEnd (a wide line strip), and glMap1 under GL_COMPILE_AND_EXECUTE
 * ("coord"). */
// conformance-class: filled
// conformance-case: 96x96 copy
// conformance-case: 128x128 copy
// conformance-case: 128x128 mesh
// conformance-case: 128x96 coord
#include "harness.h"

static GLfloat patch[2][3][3] = {{{-0.8f, -0.8f, 0}, {-0.8f, 0, 0}, {-0.8f, 0.8f, 0}},
                                 {{0.8f, -0.8f, 0}, {0.8f, 0, 0}, {0.8f, 0.8f, 0}}};
static const GLfloat kColors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                         {{0, 0, 1, 1}, {1, 1, 1, 1}}};

static void copy(GLuint list) {
  patch[0][1][0] = -0.2f; /* a dent on the left, compiled */
  glNewList(list, GL_COMPILE);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 3, &patch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &kColors[0][0][0]);
  glEndList();
  patch[0][1][0] = -1.5f; /* after compilation: ignored by the list */
  patch[1][1][0] = 1.5f;
  glCallList(list);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(16, 0, 1, 16, 0, 1);
  glEvalMesh2(GL_FILL, 0, 16, 0, 16);
}

static void mesh(GLuint list) {
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 2, 0, 1, 3, 3, &patch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &kColors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glNewList(list, GL_COMPILE);
  glEvalMesh2(GL_FILL, 0, 8, 0, 8); /* over the grid current when called */
  glEndList();
  glNewList(list + 1, GL_COMPILE);
  glMapGrid2f(8, 0, 1, 8, 0, 1);
  glCallList(list);
  glEndList();
  glMapGrid2f(16, 0, 1, 16, 0, 1); /* the lower left quarter of the patch */
  glPushMatrix();
  glTranslatef(-0.45f, 0.45f, 0);
  glScalef(0.5f, 0.5f, 1);
  glCallList(list);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.45f, -0.45f, 0);
  glScalef(0.5f, 0.5f, 1);
  glCallList(list + 1); /* sets the whole-patch grid, then meshes */
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.45f, 0.45f, 0);
  glScalef(0.4f, 0.4f, 1);
  glCallList(list); /* the grid list + 1 left behind */
  glPopMatrix();
}

static void coord(GLuint list) {
  const GLfloat curve[4][3] = {
      {-0.9f, -0.8f, 0}, {-0.3f, 1.0f, 0}, {0.3f, -1.0f, 0}, {0.9f, 0.8f, 0}};
  const GLfloat colors[2][4] = {{1, 0.3f, 0.3f, 1}, {0.3f, 0.6f, 1, 1}};
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, &colors[0][0]);
  glEndList();
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1f(24, 0, 1);
  glNewList(list + 1, GL_COMPILE);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i < 24; ++i) {
    glEvalPoint1(i);
    glEvalCoord1f(((float)i + 0.5f) / 24);
  }
  glEnd();
  glEndList();
  glLineWidth(4);
  glCallList(list + 1);
  glTranslatef(0, -0.25f, 0);
  glCallList(list + 1);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const GLuint list = glGenLists(2);
  if (harness_variant(&h, "copy"))
    copy(list);
  else if (harness_variant(&h, "mesh"))
    mesh(list);
  else
    coord(list);
  return harness_finish(&h);
}
