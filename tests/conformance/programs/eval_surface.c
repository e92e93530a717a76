/* Two-dimensional evaluators, filled and lit (spec 1.5 §5.1): a bicubic
 * Bézier patch with GL_AUTO_NORMAL drawn by glMapGrid2 + glEvalMesh2(GL_FILL)
 * (the Red Book's bezsurf/bezmesh, "bicubic"); patches of other orders
 * (2×2, 3×5, 6×3) side by side ("orders"); a rational MAP2_VERTEX_4 patch
 * (a cylinder quarter with weights, "rational"); MAP2_NORMAL instead of the
 * automatic normal, under GL_NORMALIZE ("normal_map"); part of a grid over
 * a domain that is not the map's, with a reversed v domain
 * ("partial"); and glEvalCoord2f/2d in hand-made GL_TRIANGLE_STRIPs
 * ("coord").
 * Left out, where Mesa departs from the spec: GL_FLAT meshes (the spec's
 * QUAD_STRIP rows and Mesa's triangle strips have other provoking
 * vertices), and glVertex after glEvalCoord (Mesa's later vertices take the
 * evaluated normal, though "use of evaluators has no effect on the current
 * normal"); Candela's gl tests check the spec there. The quads are split
 * on the diagonal of Mesa's triangle strips (the split is free), so even
 * coarse grids under specular light compare closely. */
// conformance-class: filled
// conformance-case: 96x96 bicubic
// conformance-case: 160x128 bicubic
// conformance-case: 160x96 orders
// conformance-case: 128x128 rational
// conformance-case: 128x128 normal_map
// conformance-case: 128x128 partial
// conformance-case: 128x128 coord
#include "harness.h"

static const GLfloat kBicubic[4][4][3] = {
    {{-1.5f, -1.5f, 3.0f}, {-0.5f, -1.5f, 1.5f}, {0.5f, -1.5f, -1.0f}, {1.5f, -1.5f, 1.5f}},
    {{-1.5f, -0.5f, 1.0f}, {-0.5f, -0.5f, 2.5f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -1.0f}},
    {{-1.5f, 0.5f, 3.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.5f}, {1.5f, 0.5f, 3.0f}},
    {{-1.5f, 1.5f, -1.5f}, {-0.5f, 1.5f, -1.5f}, {0.5f, 1.5f, 0.0f}, {1.5f, 1.5f, -1.0f}}};

/* The grid's quads run (u, v), (u, v + dv), (u + du, v + dv): clockwise
 * seen from the side ∂p/∂u × ∂p/∂v points to, so a patch's front faces are
 * on its other side. Two-sided lighting ("rational") shows it: the inside
 * of the cylinder is seen, front-facing and lit with the negated normal. */
static void light_scene(int two_sided) {
  const GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1};
  const GLfloat position[] = {0.3f, 0.5f, 1, 0};
  const GLfloat diffuse[] = {0.9f, 0.75f, 0.5f, 1};
  const GLfloat specular[] = {1, 1, 1, 1};
  const GLfloat back[] = {0.3f, 0.5f, 1, 1};
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_sided);
  glEnable(GL_DEPTH_TEST);
}

static void camera(const Harness* h, float extent) {
  const float aspect = (float)h->width / (float)h->height;
  glMatrixMode(GL_PROJECTION);
  glOrtho(-extent * aspect, extent * aspect, -extent, extent, -10, 10);
  glMatrixMode(GL_MODELVIEW);
}

static void bicubic(void) {
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kBicubic[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(20, 0, 1, 20, 0, 1);
  glRotatef(-60, 1, 0, 0);
  glRotatef(25, 0, 0, 1);
  glEvalMesh2(GL_FILL, 0, 20, 0, 20);
}

/* A patch of uorder × vorder points over [-0.8, 0.8]², with heights from a
 * fixed pattern, centred at (x, 0). */
static void patch(float x, int uorder, int vorder) {
  GLfloat points[6][6][3];
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j) {
      points[i][j][0] = -0.8f + 1.6f * (float)i / (float)(uorder - 1);
      points[i][j][1] = -0.8f + 1.6f * (float)j / (float)(vorder - 1);
      points[i][j][2] = (float)(((i * 7 + j * 3) % 5) - 2) * 0.4f;
    }
  /* ustride 18: the rows of the 6×6 array, whatever vorder is. */
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 18, uorder, 0, 1, 3, vorder, &points[0][0][0]);
  glPushMatrix();
  glTranslatef(x, 0, 0);
  glRotatef(-55, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
  glEvalMesh2(GL_FILL, 0, 16, 0, 16);
  glPopMatrix();
}

static void orders(void) {
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(16, 0, 1, 16, 0, 1);
  patch(-1.9f, 2, 2);
  patch(0, 3, 5);
  patch(1.9f, 6, 3);
}

/* A quarter cylinder: the rational quadratic quarter circle in (x, z),
 * extruded linearly along y (weights 1, 1/√2, 1). */
static void rational(void) {
  const GLfloat w = 0.70710678f;
  const GLfloat points[3][2][4] = {
      {{1, -1, 0, 1}, {1, 1, 0, 1}}, {{w, -w, w, w}, {w, w, w, w}}, {{0, -1, 1, 1}, {0, 1, 1, 1}}};
  glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &points[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(12, 0, 1, 4, 0, 1);
  glRotatef(30, 1, 0, 0);
  glRotatef(135, 0, 1, 0);
  glEvalMesh2(GL_FILL, 0, 12, 0, 4);
}

static void normal_map(void) {
  /* Normals of a bulge, not of the patch (normalised by GL_NORMALIZE). */
  const GLfloat normals[2][3][3] = {{{-2, -2, 1}, {-2, 0, 1}, {-2, 2, 1}},
                                    {{2, -2, 1}, {2, 0, 1}, {2, 2, 1}}};
  const GLfloat flat[2][2][3] = {{{-1.2f, -1.2f, 0}, {-1.2f, 1.2f, 0}},
                                 {{1.2f, -1.2f, 0}, {1.2f, 1.2f, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &flat[0][0][0]);
  glMap2f(GL_MAP2_NORMAL, 0, 1, 9, 2, 0, 1, 3, 3, &normals[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_NORMALIZE);
  glMapGrid2f(12, 0, 1, 12, 0, 1);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);
}

static void partial(void) {
  /* The map's domain is [2, 4] × [1, -1] (v reversed); the grid covers
   * [1.5, 4.5] × [1.5, -1.5] in 30 × 30 steps of 0.1, of which [6, 24] ×
   * [5, 25] is drawn: u in [2.1, 3.9], v in [1, -1], extrapolated nowhere. */
  glMap2f(GL_MAP2_VERTEX_3, 2, 4, 3, 4, 1, -1, 12, 4, &kBicubic[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(30, 1.5f, 4.5f, 30, 1.5f, -1.5f);
  glRotatef(-60, 1, 0, 0);
  glRotatef(30, 0, 0, 1);
  glEvalMesh2(GL_FILL, 6, 24, 5, 25);
}

static void coord(void) {
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kBicubic[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glRotatef(-50, 1, 0, 0);
  for (int row = 0; row < 16; ++row) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 16; ++i) {
      glEvalCoord2f((float)i / 16, (float)row / 16);
      glEvalCoord2d(i / 16.0, (row + 1) / 16.0);
    }
    glEnd();
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.05f, 0.05f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  light_scene(harness_variant(&h, "rational"));
  if (harness_variant(&h, "bicubic")) {
    camera(&h, 3.2f);
    bicubic();
  } else if (harness_variant(&h, "orders")) {
    camera(&h, 1.3f);
    orders();
  } else if (harness_variant(&h, "rational")) {
    camera(&h, 1.6f);
    rational();
  } else if (harness_variant(&h, "normal_map")) {
    camera(&h, 1.5f);
    normal_map();
  } else if (harness_variant(&h, "partial")) {
    camera(&h, 2.6f);
    partial();
  } else {
    camera(&h, 3.0f);
    coord();
  }
  return harness_finish(&h);
}
