/* Evaluator state and errors (spec 1.5 §5.1, §6.1.8, table 6.27): the
 * initial maps through glGetMapfv/dv/iv (GL_COEFF, GL_ORDER, GL_DOMAIN);
 * maps read back after glMap1d/glMap2f with strides (integers rounded);
 * the grid state through glGet in all four types; the enables through
 * glIsEnabled and glGetBooleanv; glPushAttrib(GL_EVAL_BIT / GL_ENABLE_BIT);
 * the current normal and texture coordinates after glEvalCoord (unchanged;
 * the current colour, and texture coordinates after glEvalMesh, are left
 * out: Mesa loses them, see below); and the errors
 * of every command, in display lists too. One line per check. */
// conformance-class: text
// conformance-case: 32x32
#include "error_report.h"
#include "harness.h"

static void print_map(GLenum target, const char* name, int values) {
  GLfloat f[64] = {0};
  GLdouble d[64] = {0};
  GLint i[64] = {0};
  GLint order[2] = {0, 0};
  GLfloat domain[4] = {0};
  glGetMapiv(target, GL_ORDER, order);
  glGetMapfv(target, GL_DOMAIN, domain);
  glGetMapfv(target, GL_COEFF, f);
  glGetMapdv(target, GL_COEFF, d);
  glGetMapiv(target, GL_COEFF, i);
  fprintf(out, "%s order %d %d domain %g %g %g %g\n", name, order[0], order[1], domain[0],
          domain[1], domain[2], domain[3]);
  fprintf(out, "  coeff f/d/i:");
  for (int k = 0; k < values; ++k) fprintf(out, " %g/%g/%d", f[k], d[k], i[k]);
  fprintf(out, "\n");
  report("  after reading");
}

static void print_grid(const char* when) {
  GLint segments[3] = {0}, segments2[2] = {0};
  GLfloat domain1[2] = {0}, domain2[4] = {0};
  GLdouble domain2d[4] = {0};
  GLboolean b[4] = {0};
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, segments);
  glGetFloatv(GL_MAP1_GRID_DOMAIN, domain1);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments2);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, domain2);
  glGetDoublev(GL_MAP2_GRID_DOMAIN, domain2d);
  glGetBooleanv(GL_MAP2_GRID_DOMAIN, b);
  fprintf(out, "grid %s: 1: %d [%g %g]  2: %d %d [%g %g %g %g] d [%g %g %g %g] b %d%d%d%d\n", when,
          segments[0], domain1[0], domain1[1], segments2[0], segments2[1], domain2[0], domain2[1],
          domain2[2], domain2[3], domain2d[0], domain2d[1], domain2d[2], domain2d[3], b[0], b[1],
          b[2], b[3]);
  report("  after grid");
}

static void print_enables(const char* when) {
  GLboolean b = 0;
  fprintf(out, "enables %s:", when);
  for (GLenum e = GL_MAP1_COLOR_4; e <= GL_MAP1_VERTEX_4; ++e) fprintf(out, " %d", glIsEnabled(e));
  fprintf(out, " |");
  for (GLenum e = GL_MAP2_COLOR_4; e <= GL_MAP2_VERTEX_4; ++e) {
    glGetBooleanv(e, &b);
    fprintf(out, " %d", b);
  }
  fprintf(out, " | auto normal %d\n", glIsEnabled(GL_AUTO_NORMAL));
  report("  after enables");
}

static void print_current(const char* when) {
  GLfloat n[3], t[4];
  glGetFloatv(GL_CURRENT_NORMAL, n);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  fprintf(out, "current %s: normal %g %g %g texcoord %g %g %g %g\n", when, n[0], n[1], n[2], t[0],
          t[1], t[2], t[3]);
}

static void initial_state(void) {
  GLint max_order = 0;
  glGetIntegerv(GL_MAX_EVAL_ORDER, &max_order);
  fprintf(out, "GL_MAX_EVAL_ORDER %d\n", max_order);
  print_map(GL_MAP1_COLOR_4, "MAP1_COLOR_4", 4);
  print_map(GL_MAP1_INDEX, "MAP1_INDEX", 1);
  print_map(GL_MAP1_NORMAL, "MAP1_NORMAL", 3);
  print_map(GL_MAP1_TEXTURE_COORD_4, "MAP1_TEXTURE_COORD_4", 4);
  print_map(GL_MAP1_VERTEX_4, "MAP1_VERTEX_4", 4);
  print_map(GL_MAP2_VERTEX_3, "MAP2_VERTEX_3", 3);
  print_map(GL_MAP2_TEXTURE_COORD_2, "MAP2_TEXTURE_COORD_2", 2);
  print_grid("initial");
  print_enables("initial");
}

static void defined_maps(void) {
  /* Stride 4 over 3 values; the 4th (99) is padding and never read back. */
  const GLdouble curve[3][4] = {{1.25, -2.5, 3.5, 99}, {0.4, 0.6, -0.5, 99}, {7, 8, 9.75, 99}};
  GLfloat surface[2][3][5];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      for (int c = 0; c < 5; ++c) surface[i][j][c] = (float)(i * 100 + j * 10 + c) + 0.5f;
  glMap1d(GL_MAP1_VERTEX_3, -1.5, 2.5, 4, 3, &curve[0][0]);
  report("glMap1d(GL_MAP1_VERTEX_3, -1.5, 2.5, 4, 3, curve)");
  print_map(GL_MAP1_VERTEX_3, "MAP1_VERTEX_3", 9);
  glMap2f(GL_MAP2_COLOR_4, 3, 1, 15, 2, 0.25f, 0.75f, 5, 3, &surface[0][0][0]);
  report("glMap2f(GL_MAP2_COLOR_4, 3, 1, 15, 2, 0.25, 0.75, 5, 3, surface)");
  print_map(GL_MAP2_COLOR_4, "MAP2_COLOR_4", 24);
  glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 1, 0, 2, 10, 2, &surface[0][0][0]);
  report("glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 1, 0, 2, 10, 2, surface)");
  print_map(GL_MAP2_TEXTURE_COORD_1, "MAP2_TEXTURE_COORD_1", 2);
}

static void grid_and_attributes(void) {
  glMapGrid1d(7, -2.0, 3.5);
  glMapGrid2f(5, 0.5f, 1.5f, 9, 4, -4);
  print_grid("set");
  glEnable(GL_MAP1_VERTEX_4);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_AUTO_NORMAL);
  print_enables("set");
  glPushAttrib(GL_EVAL_BIT);
  glMapGrid1f(2, 0, 1);
  glMapGrid2f(3, 0, 1, 3, 0, 1);
  glDisable(GL_MAP1_VERTEX_4);
  glEnable(GL_MAP1_COLOR_4);
  glDisable(GL_AUTO_NORMAL);
  glPopAttrib();
  print_grid("after GL_EVAL_BIT pop");
  print_enables("after GL_EVAL_BIT pop");
  glPushAttrib(GL_ENABLE_BIT);
  glMapGrid1f(3, 0, 1);
  glDisable(GL_MAP2_NORMAL);
  glEnable(GL_MAP2_VERTEX_3);
  glDisable(GL_AUTO_NORMAL);
  glPopAttrib();
  print_grid("after GL_ENABLE_BIT pop (grid kept)");
  print_enables("after GL_ENABLE_BIT pop");
  glDisable(GL_MAP1_VERTEX_4);
  glDisable(GL_MAP2_NORMAL);
  glDisable(GL_AUTO_NORMAL);
}

/* Mesa restores its current attributes after an evaluation, but the colour
 * comes back as (0, 0, 0, 0) once the primitive ends (a probe of llvmpipe
 * 22.3): the spec says evaluators leave it unchanged, so it is left out
 * here and checked by Candela's gl tests. */
static void current_values(void) {
  const GLfloat points[2][3] = {{0, 0, 0}, {1, 1, 0}};
  const GLfloat normals[2][3] = {{1, 0, 0}, {0, 1, 0}};
  const GLfloat texcoords[2][2] = {{0.25f, 0.5f}, {0.75f, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &points[0][0]);
  glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, &normals[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, &texcoords[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_NORMAL);
  glEnable(GL_MAP1_TEXTURE_COORD_2);
  glNormal3f(0, 0.6f, 0.8f);
  glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
  print_current("before");
  glBegin(GL_POINTS);
  glEvalCoord1f(0.5f);
  glEvalPoint1(1);
  glEnd();
  report("glEvalCoord1f and glEvalPoint1 in glBegin/glEnd");
  print_current("after glBegin/glEnd");
  glEvalCoord1f(0.25f);
  glMapGrid1f(4, 0, 1);
  glEvalMesh1(GL_POINT, 0, 4);
  glEvalMesh1(GL_LINE, 0, 4);
  report("glEvalCoord1f, glEvalMesh1 outside");
  /* Only the normal: Mesa's meshes cut the current texture coordinates to
   * the map's two (0.1, 0.2, 0, 1), against the spec (gl tests check it). */
  GLfloat n[3];
  glGetFloatv(GL_CURRENT_NORMAL, n);
  fprintf(out, "current after meshes: normal %g %g %g\n", n[0], n[1], n[2]);
  glDisable(GL_MAP1_NORMAL);
  glDisable(GL_MAP1_TEXTURE_COORD_2);
  glDisable(GL_MAP1_VERTEX_3);
}

static void errors(void) {
  const GLfloat p[64] = {0};
  static const GLdouble p4d[900] = {0};
  GLfloat v[64];
  CHECK(glMap1f(0x1234, 0, 1, 3, 2, p));
  CHECK(glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p));
  CHECK(glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p));
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p));
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p));
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, -1, p));
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p));
  CHECK(glMap1f(GL_MAP1_COLOR_4, 0, 1, 3, 2, p));
  CHECK(glMap1f(0x1234, 1, 1, 3, 2, p));
  CHECK(glMap1f(0x1234, 0, 1, 0, 2, p));
  CHECK(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 2, 2, 6, 2, p));
  CHECK(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 0, p));
  CHECK(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 31, 0, 1, 6, 2, p));
  CHECK(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 6, 2, p));
  CHECK(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 1, 2, p));
  CHECK(glMap2f(0x1234, 0, 1, 3, 2, 0, 1, 6, 2, p));
  /* No points: GL_INVALID_VALUE (Mesa checks that for glMap1 only; its
   * glMap2 accepts a null pointer and defines a map without points). */
  CHECK(glMap1d(GL_MAP1_INDEX, 0, 1, 1, 30, NULL));
  CHECK(glMap2d(GL_MAP2_INDEX, 0, 1, 1, 30, 0, 1, 30, 30, (const GLdouble*)p4d));
  CHECK(glMapGrid1f(0, 0, 1));
  CHECK(glMapGrid1f(-3, 0, 1));
  CHECK(glMapGrid1f(1, 1, 1));
  CHECK(glMapGrid2f(1, 0, 1, 0, 0, 1));
  CHECK(glMapGrid2d(0, 0, 1, 2, 0, 1));
  CHECK(glEvalMesh1(GL_FILL, 0, 1));
  CHECK(glEvalMesh1(0x1234, 0, 1));
  CHECK(glEvalMesh2(0x1234, 0, 1, 0, 1));
  CHECK(glEvalMesh1(GL_LINE, 5, 1));
  CHECK(glEvalMesh2(GL_FILL, 5, 1, 0, 3));
  CHECK(glGetMapfv(0x1234, GL_ORDER, v));
  CHECK(glGetMapfv(GL_MAP1_VERTEX_3, 0x1234, v));
  CHECK(glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_3, v));
  CHECK(glGetMapiv(GL_MAP2_VERTEX_3, GL_COEFF + 3, (GLint*)v));
  CHECK(glEvalCoord1f(0.5f));
  CHECK(glEvalPoint2(3, 4));
  CHECK_IN_BEGIN(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p));
  CHECK_IN_BEGIN(glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p));
  CHECK_IN_BEGIN(glMap1f(0x1234, 1, 1, 3, 2, p));
  CHECK_IN_BEGIN(glMapGrid1f(2, 0, 1));
  CHECK_IN_BEGIN(glMapGrid2f(0, 0, 1, 2, 0, 1));
  CHECK_IN_BEGIN(glEvalMesh1(GL_LINE, 0, 2));
  CHECK_IN_BEGIN(glEvalMesh2(0x1234, 0, 2, 0, 2));
  CHECK_IN_BEGIN(glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, v));
  CHECK_IN_BEGIN(glEvalCoord1f(0.5f));
  CHECK_IN_BEGIN(glEvalCoord2f(0.5f, 0.5f));
  CHECK_IN_BEGIN(glEvalPoint1(1));
  CHECK_IN_BEGIN(glEvalPoint2(1, 1));
  glActiveTexture(GL_TEXTURE1);
  CHECK(glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p));
  CHECK(glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, p));
  CHECK(glMapGrid1f(2, 0, 1));
  glActiveTexture(GL_TEXTURE0);
}

static void list_errors(void) {
  const GLfloat p[64] = {0};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p);
  glMapGrid1f(0, 0, 1);
  glEvalMesh2(GL_POLYGON, 0, 1, 0, 1);
  glEndList();
  report("compiling bad glMap1f, glMapGrid1f, glEvalMesh2");
  glCallList(list);
  report("glCallList (first error kept)");
  glNewList(list, GL_COMPILE);
  glMapGrid1f(0, 0, 1);
  glEndList();
  glCallList(list);
  report("glCallList(glMapGrid1f(0, 0, 1))");
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  report("initial");
  initial_state();
  defined_maps();
  grid_and_attributes();
  current_values();
  errors();
  list_errors();
  fclose(out);
  harness_end(&h);
  return 0;
}
