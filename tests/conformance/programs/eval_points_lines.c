/* Evaluator grids as points and lines (spec 1.5 §5.1): glEvalMesh1 and
 * glEvalMesh2 in GL_POINT mode and glEvalPoint1/glEvalPoint2 between
 * glBegin(GL_POINTS) and glEnd ("points"; the points class), and
 * glEvalMesh2(GL_LINE), the u lines then the v lines of a curved patch,
 * over part of the grid and with a colour map ("mesh_lines"; the same
 * pixels as Mesa for aliased lines needs the same vertices, and gets them). */
// conformance-class: points
// conformance-case: 64x64 points
// conformance-case: 128x96 points
// conformance-case: 96x96 mesh_lines
// conformance-case: 128x128 mesh_lines
#include "harness.h"

static const GLfloat kPatch[3][3][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0, 0.5f}, {-0.7f, 0.9f, 0}},
                                        {{0, -0.7f, 0.5f}, {0, 0, -0.5f}, {0.1f, 0.9f, 0.5f}},
                                        {{0.9f, -0.9f, 0}, {0.8f, 0.1f, 0.5f}, {0.9f, 0.8f, 0}}};

static void points(void) {
  const GLfloat curve[3][3] = {{-0.9f, 0.6f, 0}, {0, 1.3f, 0}, {0.9f, 0.6f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &curve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(12, 0, 1);
  glPointSize(3);
  glColor3f(1, 1, 0);
  glEvalMesh1(GL_POINT, 0, 12);
  glColor3f(1, 0.3f, 0.3f);
  glBegin(GL_POINTS);
  for (int i = 0; i <= 12; i += 3) glEvalPoint1(i);
  glEnd();
  glTranslatef(0, -0.2f, 0);
  glColor3f(0.3f, 1, 0.3f);
  glEvalMesh1(GL_POINT, 3, 9);

  glLoadIdentity();
  glScalef(0.6f, 0.5f, 1);
  glTranslatef(0, -0.6f, 0);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, &kPatch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(8, 0, 1, 6, 0, 1);
  glPointSize(2);
  glColor3f(0.5f, 0.8f, 1);
  glEvalMesh2(GL_POINT, 0, 8, 0, 6);
  glColor3f(1, 1, 1);
  glPointSize(1);
  glBegin(GL_POINTS);
  for (int j = 0; j <= 6; ++j) glEvalPoint2(j, j);
  glEnd();
}

static void mesh_lines(void) {
  const GLfloat colors[2][2][4] = {{{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}},
                                   {{0.2f, 0.4f, 1, 1}, {1, 1, 0.2f, 1}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, &kPatch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(10, 0, 1, 8, 0, 1);
  glEvalMesh2(GL_LINE, 1, 9, 0, 8);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "points"))
    points();
  else
    mesh_lines();
  return harness_finish(&h);
}
