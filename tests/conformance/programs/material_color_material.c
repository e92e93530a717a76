/* glColorMaterial modes with GL_COLOR_MATERIAL (spec 2.1 §2.14.3: the
 * current colour replaces the named material terms): AMBIENT, DIFFUSE,
 * AMBIENT_AND_DIFFUSE, SPECULAR and EMISSION on the front face, with a
 * different colour per vertex of the sphere so the tracked term changes from
 * vertex to vertex, and coloured vertex alphas (the lit alpha is the diffuse
 * alpha, so it tracks only in DIFFUSE / AMBIENT_AND_DIFFUSE). */
// conformance-class: filled
// conformance-case: 64x64 ambient
// conformance-case: 128x128 ambient
// conformance-case: 96x96 diffuse
// conformance-case: 128x128 diffuse
// conformance-case: 96x96 ambient_and_diffuse
// conformance-case: 128x96 specular
// conformance-case: 128x128 emission
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

static GLenum mode_of(const Harness* h) {
  if (harness_variant(h, "ambient")) return GL_AMBIENT;
  if (harness_variant(h, "diffuse")) return GL_DIFFUSE;
  if (harness_variant(h, "specular")) return GL_SPECULAR;
  if (harness_variant(h, "emission")) return GL_EMISSION;
  return GL_AMBIENT_AND_DIFFUSE;
}

/* A sphere whose vertex colours vary with position. */
static void coloured_sphere(float cx, float cy, float cz, float r) {
  for (int j = 0; j < 12; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 24; ++i) {
      for (int k = 1; k >= 0; --k) {
        const double u = -2 * LIT_PI * i / 24, v = -LIT_PI / 2 + LIT_PI * (j + k) / 12;
        glColor4f(0.5f + 0.5f * (float)cos(u), 0.5f + 0.5f * (float)sin(v), (float)(j + k) / 12,
                  0.25f + 0.05f * (float)(i % 12));
        lit_sphere_vertex(cx, cy, cz, r, u, v);
      }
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
  lit_light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
  lit_material4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1);
  lit_material4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.4f, 0.6f, 0.3f, 0.8f);
  lit_material4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 15);
  glColorMaterial(GL_FRONT, mode_of(&h));
  glEnable(GL_COLOR_MATERIAL);
  coloured_sphere(-0.7f, 0, -4, 1);
  glColor4f(0.9f, 0.3f, 0.6f, 0.6f);
  lit_sphere(1.2f, 0.4f, -4, 0.6f, 20, 12);
  glColor3f(0.2f, 0.4f, 0.8f);
  lit_grid(-4, -3, 4, 3, -7, 12);
  return harness_finish(&h);
}
