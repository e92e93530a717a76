/* The specular exponent (spec 2.1 §2.14.1: (n ⊙ ĥ)^s_rm, zero when n·VP ≤
 * 0): shininess 0 (the specular term is constant s_cm·s_cli wherever n·VP >
 * 0), 1, 5, 50, 128, on spheres and a grid, with the legal fractional 0.5,
 * plus the glMaterialf / glMateriali forms. */
// conformance-class: filled
// conformance-case: 64x64 s0
// conformance-case: 128x128 s0
// conformance-case: 96x96 s1
// conformance-case: 128x128 s1
// conformance-case: 96x96 s5
// conformance-case: 128x96 s50
// conformance-case: 128x128 s128
// conformance-case: 96x96 s0.5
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
  glEnable(GL_LIGHT1);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT1, GL_POSITION, 1.5f, -0.5f, -2.5f, 1);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.6f, 1);
  lit_light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.8f, 0.4f, 1);
  const float s = (float)atof(h.variant + 1);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.3f, 0.3f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, s);
  lit_sphere(-0.8f, 0.2f, -4, 0.9f, 32, 20);
  glMateriali(GL_FRONT, GL_SHININESS, (int)s);
  lit_sphere(1.1f, -0.2f, -3.6f, 0.6f, 24, 16);
  glMaterialf(GL_FRONT, GL_SHININESS, s);
  lit_grid(-4, -3, 4, 3, -7, 16);
  return harness_finish(&h);
}
