/* glMaterial between glBegin and glEnd (spec 2.1 §2.6.3 lists it among the
 * commands allowed there; §2.14.2: it changes the material of the vertices
 * that follow, so a primitive can vary its material per vertex): a grid and
 * a sphere whose diffuse, specular, shininess or emission change at every
 * vertex, on the front, the back (two-sided) and both faces, with flat and
 * smooth shading; the material after glEnd is the last one set; with
 * GL_COLOR_MATERIAL tracking DIFFUSE, the per-vertex glMaterial of the
 * diffuse is ignored while the ambient one applies (variant tracked).
 *
 * Mesa bug worked around on the oracle side only (see
 * material_color_material_faces.c): per-vertex GL_BACK materials lose their
 * green and blue in Mesa 22.3, so in the "back" variant, where every face
 * drawn with per-vertex back materials is a back face, the oracle sets them
 * for FRONT_AND_BACK, which the spec renders identically there. */
// conformance-class: filled
// conformance-case: 64x64 diffuse
// conformance-case: 128x128 diffuse
// conformance-case: 96x96 specular
// conformance-case: 128x96 emission
// conformance-case: 128x128 back
// conformance-case: 96x96 flat
// conformance-case: 96x96 after
// conformance-case: 128x96 tracked
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

static GLenum pname = GL_DIFFUSE;
static GLenum face = GL_FRONT;
static int tracked = 0; /* GL_COLOR_MATERIAL tracks the diffuse */

static void vertex_material(int k) {
  const float a = 0.5f + 0.5f * sinf(0.7f * (float)k), b = 0.5f + 0.5f * cosf(0.3f * (float)k);
  if (tracked) {
    glColor3f(b, 0.3f, a);
    lit_material4(face, GL_DIFFUSE, 1, 1, 1, 1); /* ignored: tracked */
    lit_material4(face, GL_AMBIENT, a, 0.2f, 0.1f, 1);
  } else if (pname == GL_SPECULAR) {
    lit_material4(face, GL_SPECULAR, a, b, 1 - a, 1);
    glMaterialf(face, GL_SHININESS, 2.0f + 60.0f * b);
  } else if (pname == GL_EMISSION) {
    lit_material4(face, GL_EMISSION, 0.5f * a, 0.3f * b, 0.2f, 1);
  } else {
    lit_material4(face, pname, a, b, 1 - 0.5f * a, 0.5f + 0.5f * b);
  }
}

/* A grid over [-1, 1]², normal (0, 0, 1), a new material at every vertex. */
static void material_grid(int n) {
  int k = 0;
  glNormal3f(0, 0, 1);
  for (int j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= n; ++i) {
      const float x = -1 + 2.0f * (float)i / (float)n;
      vertex_material(k++);
      glVertex3f(x, -1 + 2.0f * (float)(j + 1) / (float)n, 0);
      vertex_material(k++);
      glVertex3f(x, -1 + 2.0f * (float)j / (float)n, 0);
    }
    glEnd();
  }
}

static void material_sphere(float cx, float cy, float cz, float r) {
  int k = 0;
  for (int j = 0; j < 10; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 20; ++i) {
      const double u = -2 * LIT_PI * i / 20;
      vertex_material(k++);
      lit_sphere_vertex(cx, cy, cz, r, u, -LIT_PI / 2 + LIT_PI * (j + 1) / 10);
      vertex_material(k++);
      lit_sphere_vertex(cx, cy, cz, r, u, -LIT_PI / 2 + LIT_PI * j / 10);
    }
    glEnd();
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
  if (harness_variant(&h, "specular")) pname = GL_SPECULAR;
  if (harness_variant(&h, "emission")) pname = GL_EMISSION;
  if (harness_variant(&h, "flat")) glShadeModel(GL_FLAT), pname = GL_AMBIENT_AND_DIFFUSE;
  if (harness_variant(&h, "back")) {
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    face = GL_BACK;
#ifdef CONFORMANCE_ORACLE_IS_MESA
    face = GL_FRONT_AND_BACK;
#endif
  }
  if (harness_variant(&h, "after")) face = GL_FRONT_AND_BACK;
  if (harness_variant(&h, "tracked")) {
    tracked = 1;
    lit_model_ambient(0.6f, 0.6f, 0.6f, 1);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  }
  glPushMatrix();
  glTranslatef(-1, 0, -4.5f);
  if (harness_variant(&h, "back")) glRotatef(150, 0, 1, 0);
  material_grid(8);
  glPopMatrix();
  if (harness_variant(&h, "back")) {
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    face = GL_FRONT_AND_BACK;
  }
  material_sphere(1.1f, 0.2f, -4, 0.8f);
  /* After glEnd the material is the last one set inside. */
  lit_sphere(0, -1.1f, -5, 0.4f, 16, 10);
  return harness_finish(&h);
}
