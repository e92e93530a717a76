/* One-dimensional evaluators (spec 1.5 §5.1) drawn as lines: a cubic
 * Bézier curve through glMapGrid1 + glEvalMesh1(GL_LINE) ("mesh"), the
 * same curve by glEvalCoord1 between glBegin(GL_LINE_STRIP) and glEnd
 * ("coord", with glEvalPoint1 and glEvalCoord1d/fv/dv mixed in), a rational
 * MAP1_VERTEX_4 quarter circle overriding an enabled MAP1_VERTEX_3
 * ("rational"), a colour map along an order-6 curve over the domain [2, 5]
 * with glMapGrid1d ("color"), and a curve of the highest order,
 * GL_MAX_EVAL_ORDER = 30 ("high_order"). */
// conformance-class: lines
// conformance-case: 64x64 mesh
// conformance-case: 128x96 mesh
// conformance-case: 96x96 coord
// conformance-case: 96x96 rational
// conformance-case: 128x128 color
// conformance-case: 96x96 high_order
#include <math.h>

#include "harness.h"

static const GLfloat kCubic[4][3] = {
    {-0.9f, -0.8f, 0}, {-0.4f, 0.95f, 0}, {0.35f, -0.9f, 0}, {0.9f, 0.7f, 0}};

static void cubic_map(void) {
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &kCubic[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
}

/* A quarter circle of radius 0.8 about (-0.4, -0.4): the rational
 * quadratic with weights 1, 1/√2, 1 (homogeneous control points). */
static void rational_quarter_circle(void) {
  const GLfloat w = 0.70710678f;
  const GLfloat points[3][4] = {
      {0.4f, -0.4f, 0, 1}, {0.4f * w, 0.4f * w, 0, w}, {-0.4f, 0.4f, 0, 1}};
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, &points[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glColor3f(1, 0.6f, 0.2f);
  glMapGrid1f(24, 0, 1);
  glEvalMesh1(GL_LINE, 0, 24);
}

static void color_curve(void) {
  /* An order-6 curve on the domain [2, 5], stride 5 (two floats of padding). */
  const GLfloat points[6][5] = {{-0.9f, 0, 0, 7, 7},     {-0.6f, 0.9f, 0, 7, 7},
                                {-0.2f, -0.9f, 0, 7, 7}, {0.2f, 0.9f, 0, 7, 7},
                                {0.6f, -0.9f, 0, 7, 7},  {0.9f, 0.1f, 0, 7, 7}};
  const GLfloat colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0.2f, 0.4f, 1, 1}};
  glMap1f(GL_MAP1_VERTEX_3, 2, 5, 5, 6, &points[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 2, 5, 4, 3, &colors[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glMapGrid1d(40, 2.0, 5.0);
  glShadeModel(GL_SMOOTH);
  glEvalMesh1(GL_LINE, 0, 40);
  /* The middle half again, lower down, from grid points 10 to 30. */
  glPushMatrix();
  glTranslatef(0, -0.05f, 0);
  glScalef(1, 0.5f, 1);
  glEvalMesh1(GL_LINE, 10, 30);
  glPopMatrix();
}

static void high_order_curve(void) {
  GLfloat points[30][3];
  for (int i = 0; i < 30; ++i) {
    const float a = (float)i / 29.0f * 6.2831853f;
    points[i][0] = -0.9f + 1.8f * (float)i / 29.0f;
    points[i][1] = 0.9f * sinf(3 * a);
    points[i][2] = 0;
  }
  glMap1f(GL_MAP1_VERTEX_3, -1, 1, 3, 30, &points[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(60, -1, 1);
  glEvalMesh1(GL_LINE, 0, 60);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 0.5f);
  if (harness_variant(&h, "mesh")) {
    cubic_map();
    glMapGrid1f(30, 0, 1);
    glEvalMesh1(GL_LINE, 0, 30);
    glColor3f(0.4f, 1, 1);
    glMapGrid1f(10, 1, 0); /* a reversed grid, coarser, shifted up */
    glTranslatef(0, 0.1f, 0);
    glEvalMesh1(GL_LINE, 0, 10);
  } else if (harness_variant(&h, "coord")) {
    cubic_map();
    glMapGrid1f(20, 0, 1);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 20; ++i) {
      const GLdouble u = i / 20.0;
      const GLfloat uf = (GLfloat)u;
      switch (i % 4) {
        case 0:
          glEvalCoord1f(uf);
          break;
        case 1:
          glEvalCoord1d(u);
          break;
        case 2:
          glEvalCoord1fv(&uf);
          break;
        default:
          glEvalPoint1(i);
          break;
      }
    }
    glEnd();
    glColor3f(1, 0.3f, 0.3f);
    glBegin(GL_LINES);
    for (int i = 0; i < 20; ++i) {
      const GLdouble u = i / 20.0;
      glEvalCoord1dv(&u);
    }
    glEnd();
  } else if (harness_variant(&h, "rational")) {
    cubic_map(); /* enabled too: MAP1_VERTEX_4 wins */
    rational_quarter_circle();
  } else if (harness_variant(&h, "color")) {
    color_curve();
  } else {
    high_order_curve();
  }
  return harness_finish(&h);
}
