/* The GLU matrix helpers as numbers: the matrices gluPerspective, gluLookAt,
 * gluOrtho2D and gluPickMatrix leave on the stacks (glGetFloatv: the GL
 * stacks are float, so Candela and Mesa must agree to the bit), what
 * gluProject / gluUnProject / gluUnProject4 return, and GLU's strings and
 * extension check. Printed to six significant digits for the double
 * results, whose last bits depend on the order of a 4×4 inversion, and with
 * round-off around zero cleaned. */
// conformance-class: text
// conformance-case: 16x16
#include <GL/glu.h>
#include <math.h>

#include "harness.h"

/* Round-off of the inversion around an exact zero is noise, not a result. */
static double clean(double v) {
  return fabs(v) < 1e-9 ? 0.0 : v;
}

static void print_matrix(FILE* out, const char* name, GLenum which) {
  GLfloat m[16];
  glGetFloatv(which, m);
  fprintf(out, "%s:", name);
  for (int i = 0; i < 16; ++i) fprintf(out, " %a", m[i]);
  fprintf(out, "\n");
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  FILE* out = harness_open_text(&h);

  glMatrixMode(GL_PROJECTION);
  gluPerspective(45.0, 4.0 / 3.0, 0.1, 100.0);
  print_matrix(out, "perspective", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  gluPerspective(120.0, 0.5, 2.0, 3.0);
  print_matrix(out, "perspective_wide", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  gluOrtho2D(-1.5, 2.5, -0.5, 7.0);
  print_matrix(out, "ortho2d", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  GLint viewport[4] = {10, 20, 300, 200};
  gluPickMatrix(100.5, 80.25, 5.0, 7.0, viewport);
  print_matrix(out, "pick", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  gluPerspective(60.0, 1.5, 1.0, 50.0);

  glMatrixMode(GL_MODELVIEW);
  gluLookAt(3.0, 4.0, 5.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
  print_matrix(out, "lookat", GL_MODELVIEW_MATRIX);
  glLoadIdentity();
  gluLookAt(0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0);
  print_matrix(out, "lookat_down", GL_MODELVIEW_MATRIX);
  glLoadIdentity();
  gluLookAt(-2.0, 1.0, 7.0, 1.0, -1.0, 0.0, 0.3, 1.0, 0.1);

  GLdouble model[16], projection[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  static const double points[4][3] = {{0, 0, 0}, {1, -1, 0.5}, {-2, 3, -4}, {0.25, 0.5, 2}};
  for (int i = 0; i < 4; ++i) {
    double wx, wy, wz, ox, oy, oz, ow;
    int ok = gluProject(points[i][0], points[i][1], points[i][2], model, projection, viewport, &wx,
                        &wy, &wz);
    fprintf(out, "project %d: %d %.6g %.6g %.6g\n", i, ok, wx, wy, wz);
    ok = gluUnProject(wx, wy, wz, model, projection, viewport, &ox, &oy, &oz);
    fprintf(out, "unproject %d: %d %.6g %.6g %.6g\n", i, ok, clean(ox), clean(oy), clean(oz));
    ok = gluUnProject4(wx, wy, 0.5 + 0.25 * wz, 1.0, model, projection, viewport, 0.5, 0.75, &ox,
                       &oy, &oz, &ow);
    fprintf(out, "unproject4 %d: %d %.6g %.6g %.6g\n", i, ok, clean(ox / ow), clean(oy / ow),
            clean(oz / ow));
  }
  static const GLdouble singular[16] = {0};
  double x, y, z;
  fprintf(out, "singular: %d\n",
          gluUnProject(1, 1, 0.5, singular, projection, viewport, &x, &y, &z));

  static const GLenum errors[] = {GL_NO_ERROR,
                                  GL_INVALID_ENUM,
                                  GL_INVALID_VALUE,
                                  GL_INVALID_OPERATION,
                                  GL_STACK_OVERFLOW,
                                  GL_STACK_UNDERFLOW,
                                  GL_OUT_OF_MEMORY,
                                  GLU_INVALID_ENUM,
                                  GLU_INVALID_VALUE,
                                  GLU_OUT_OF_MEMORY,
                                  GLU_INCOMPATIBLE_GL_VERSION,
                                  GLU_INVALID_OPERATION,
                                  GLU_TESS_ERROR1,
                                  GLU_TESS_ERROR6,
                                  12345};
  for (unsigned i = 0; i < sizeof errors / sizeof errors[0]; ++i) {
    const GLubyte* s = gluErrorString(errors[i]);
    fprintf(out, "error %u: %s\n", errors[i], s ? (const char*)s : "(null)");
  }
  fprintf(out, "version: %s\n", (const char*)gluGetString(GLU_VERSION));
  fprintf(out, "bad string: %s\n", gluGetString(GL_VENDOR) ? "non-null" : "null");
  fprintf(out, "check: %d %d %d\n",
          gluCheckExtension((const GLubyte*)"GL_EXT_b", (const GLubyte*)"GL_EXT_a GL_EXT_b"),
          gluCheckExtension((const GLubyte*)"GL_EXT", (const GLubyte*)"GL_EXT_a GL_EXT_b"),
          gluCheckExtension((const GLubyte*)"GL_EXT_a", (const GLubyte*)""));
  fclose(out);
  harness_end(&h);
  return 0;
}
