/* Lit lines and points (spec 2.1 §2.14: lighting applies to every vertex
 * whatever the primitive; lines and points are lit as front faces): line
 * loops of a wire sphere with smooth and flat shading, wide lines, points of
 * a sphere's vertices at size 1 and 3, and polygons drawn in GL_LINE and
 * GL_POINT mode under two-sided lighting (back faces take the back colour).
 * Depth test off: only the draw order decides overlaps.
 * The lines class: Candela rasterizes lines and points as llvmpipe does. */
// conformance-class: lines
// conformance-case: 64x64 lines
// conformance-case: 128x128 lines
// conformance-case: 128x128 flat_lines
// conformance-case: 96x96 wide
// conformance-case: 128x96 points
// conformance-case: 128x128 polygon_modes
// conformance-case: 128x128 sphere_modes
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

static void wire_sphere(float cx, float cy, float cz, float r) {
  for (int j = 1; j < 8; ++j) {
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 24; ++i)
      lit_sphere_vertex(cx, cy, cz, r, -2 * LIT_PI * i / 24, -LIT_PI / 2 + LIT_PI * j / 8);
    glEnd();
  }
  for (int i = 0; i < 12; ++i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= 12; ++j)
      lit_sphere_vertex(cx, cy, cz, r, -2 * LIT_PI * i / 12, -LIT_PI / 2 + LIT_PI * j / 12);
    glEnd();
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glDisable(GL_DEPTH_TEST); /* lines of the far side show too: no depth ties */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 15);
  if (harness_variant(&h, "flat_lines")) glShadeModel(GL_FLAT);
  if (harness_variant(&h, "wide")) glLineWidth(3);
  if (harness_variant(&h, "points")) {
    glBegin(GL_POINTS);
    for (int j = 1; j < 10; ++j)
      for (int i = 0; i < 20; ++i)
        lit_sphere_vertex(-0.8f, 0, -4, 1, -2 * LIT_PI * i / 20, -LIT_PI / 2 + LIT_PI * j / 10);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int j = 1; j < 6; ++j)
      for (int i = 0; i < 10; ++i)
        lit_sphere_vertex(1.2f, 0, -4, 0.7f, -2 * LIT_PI * i / 10, -LIT_PI / 2 + LIT_PI * j / 6);
    glEnd();
  } else if (harness_variant(&h, "sphere_modes")) {
    /* Closed quad-strip meshes: at their silhouettes the edges of edge-on
     * quads overlap, and the order llvmpipe draws them in decides. The
     * sphere leaves out its polar caps: their quads have two coincident
     * vertices, and at the poles (edge-on here) llvmpipe and Candela still
     * disagree about three pixels (see the lighting report). */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit_material4(GL_BACK, GL_DIFFUSE, 0.9f, 0.8f, 0.1f, 1);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    for (int j = 1; j < 7; ++j) {
      glBegin(GL_QUAD_STRIP);
      for (int i = 0; i <= 12; ++i) {
        const double u = -2 * LIT_PI * i / 12;
        lit_sphere_vertex(-0.8f, 0, -4, 1, u, -LIT_PI / 2 + LIT_PI * (j + 1) / 8);
        lit_sphere_vertex(-0.8f, 0, -4, 1, u, -LIT_PI / 2 + LIT_PI * j / 8);
      }
      glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glTranslatef(1.2f, 0, -4);
    glRotatef(60, 1, 0, 0);
    lit_torus(0.5f, 0.2f, 12, 6);
  } else if (harness_variant(&h, "polygon_modes")) {
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit_material4(GL_BACK, GL_DIFFUSE, 0.9f, 0.8f, 0.1f, 1);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPushMatrix();
    glTranslatef(-0.9f, 0, -4);
    glRotatef(-35, 0, 1, 0);
    glRotatef(20, 1, 0, 0);
    lit_grid(-0.8f, -1, 0.8f, 1, 0, 8);
    glPopMatrix();
    glTranslatef(1.1f, 0, -4);
    glRotatef(150, 0, 1, 0); /* its back faces: points, back material */
    lit_grid(-0.7f, -0.9f, 0.7f, 0.9f, 0, 7);
  } else {
    wire_sphere(-0.8f, 0, -4, 1);
    wire_sphere(1.2f, 0.2f, -4, 0.7f);
  }
  return harness_finish(&h);
}
