/* Distance attenuation of a positional light (spec 2.1 §2.14.1: att = 1 /
 * (k0 + k1·d + k2·d²)): constant only (k0 = 2 halves everything, k0 = 0.5
 * saturates), linear, quadratic, all three, and k0 = 0 with a linear term;
 * a directional light ignores the coefficients. A long grid receding in
 * depth shows the fall-off. */
// conformance-class: filled
// conformance-case: 64x64 constant
// conformance-case: 96x96 bright
// conformance-case: 128x128 linear
// conformance-case: 128x96 quadratic
// conformance-case: 160x120 mixed
// conformance-case: 96x96 k0zero
// conformance-case: 96x96 directional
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
  lit_light4(GL_LIGHT0, GL_POSITION, 0, 1, -2, harness_variant(&h, "directional") ? 0.0f : 1.0f);
  lit_light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
  float k0 = 1, k1 = 0, k2 = 0;
  if (harness_variant(&h, "constant")) k0 = 2;
  if (harness_variant(&h, "bright")) k0 = 0.5f;
  if (harness_variant(&h, "linear")) k1 = 0.5f;
  if (harness_variant(&h, "quadratic")) k2 = 0.15f;
  if (harness_variant(&h, "mixed")) k0 = 0.3f, k1 = 0.2f, k2 = 0.05f;
  if (harness_variant(&h, "k0zero")) k0 = 0, k1 = 0.6f;
  if (harness_variant(&h, "directional")) k0 = 3, k1 = 2, k2 = 1;
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k0);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k1);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k2);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  glPushMatrix();
  glRotatef(-75, 1, 0, 0); /* the grid recedes from y = -1 to far away */
  lit_grid(-3, 0, 3, 14, -1.5f, 24);
  glPopMatrix();
  lit_sphere(0.8f, 0.2f, -3.5f, 0.5f, 20, 12);
  lit_sphere(-1.5f, 0.6f, -8, 0.7f, 20, 12);
  return harness_finish(&h);
}
