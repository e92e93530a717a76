/* One directional light (position w = 0) alone on a tessellated sphere and a
 * grid behind it (spec 2.1 §2.14.1: VP is the light's direction, no
 * attenuation): straight from the eye, oblique, coloured with a specular
 * highlight, and grazing (most of the sphere faces away: n·VP ≤ 0 leaves
 * only the ambient terms, and no specular, f_i = 0). */
// conformance-class: filled
// conformance-case: 64x64 front
// conformance-case: 128x128 front
// conformance-case: 128x96 oblique
// conformance-case: 160x120 coloured
// conformance-case: 96x96 grazing
// conformance-case: 256x256 coloured
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (harness_variant(&h, "oblique")) {
    lit_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
  } else if (harness_variant(&h, "coloured")) {
    lit_light4(GL_LIGHT0, GL_POSITION, -1, 2, 2, 0);
    lit_light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.6f, 0.3f, 1);
    lit_light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.8f, 1, 1);
    lit_light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.05f, 0.2f, 1);
    lit_material4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
  } else if (harness_variant(&h, "grazing")) {
    lit_light4(GL_LIGHT0, GL_POSITION, 1, 0, 0.05f, 0);
    lit_material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 8);
  }
  lit_sphere(0, 0, -4, 1.2f, 32, 20);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.4f, 1);
  lit_grid(-4, -3, 4, 3, -7, 12);
  return harness_finish(&h);
}
