/* The spot exponent (spec 2.1 §2.14.1: spot_i = (−VP ⊙ ŝ)^s_rli inside the
 * cone): exponent 0 (a hard-edged disc), 1, 10 and 128 (a narrow hot spot),
 * with a wide cutoff, on a grid and a sphere. */
// conformance-class: filled
// conformance-case: 64x64 e0
// conformance-case: 128x128 e0
// conformance-case: 96x96 e1
// conformance-case: 128x96 e10
// conformance-case: 128x128 e128
#include <stdlib.h>

#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_model_ambient(0.05f, 0.05f, 0.05f, 1);
  lit_light4(GL_LIGHT0, GL_POSITION, 0, 0.5f, -1.5f, 1);
  lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0.05f, -0.1f, -1, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, (float)atof(h.variant + 1));
  lit_grid(-3, -2.5f, 3, 2.5f, -6, 40);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 16);
  lit_sphere(0.7f, -0.3f, -4.2f, 0.7f, 24, 16);
  return harness_finish(&h);
}
