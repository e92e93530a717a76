/* A directional, a point and a spot light together with ambient (spec 2.1
 * §2.14.1: the per-light terms add up, then clamp), coloured so each light's
 * share shows, on two spheres, a torus and a grid; each combination of two
 * and all three. */
// conformance-class: filled
// conformance-case: 64x64 all
// conformance-case: 128x128 all
// conformance-case: 256x192 all
// conformance-case: 96x96 dir_point
// conformance-case: 96x96 point_spot
// conformance-case: 128x96 dir_spot
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  lit_model_ambient(0.1f, 0.1f, 0.1f, 1);
  const int all = harness_variant(&h, "all");
  /* Light 1: directional, red-ish. */
  lit_light4(GL_LIGHT1, GL_POSITION, -1, 1, 1, 0);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.2f, 0.2f, 1);
  lit_light4(GL_LIGHT1, GL_SPECULAR, 1, 0.5f, 0.5f, 1);
  /* Light 3: a point light, green-ish, with linear attenuation. */
  lit_light4(GL_LIGHT3, GL_POSITION, 2, -1, -2, 1);
  lit_light4(GL_LIGHT3, GL_DIFFUSE, 0.2f, 0.9f, 0.3f, 1);
  lit_light4(GL_LIGHT3, GL_SPECULAR, 0.5f, 1, 0.5f, 1);
  lit_light4(GL_LIGHT3, GL_AMBIENT, 0.05f, 0.1f, 0.05f, 1);
  glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.2f);
  /* Light 6: a blue spot from above. */
  lit_light4(GL_LIGHT6, GL_POSITION, 0, 3, -4, 1);
  lit_light4(GL_LIGHT6, GL_SPOT_DIRECTION, 0, -1, -0.3f, 0);
  lit_light4(GL_LIGHT6, GL_DIFFUSE, 0.3f, 0.4f, 1, 1);
  lit_light4(GL_LIGHT6, GL_SPECULAR, 0.3f, 0.4f, 1, 1);
  glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 35);
  glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 3);
  if (all || strstr(h.variant, "dir")) glEnable(GL_LIGHT1);
  if (all || strstr(h.variant, "point")) glEnable(GL_LIGHT3);
  if (all || strstr(h.variant, "spot")) glEnable(GL_LIGHT6);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  lit_sphere(-1.2f, 0.4f, -4.5f, 0.8f, 24, 16);
  lit_sphere(1.1f, -0.5f, -3.8f, 0.6f, 24, 16);
  glPushMatrix();
  glTranslatef(0.2f, 1.2f, -5);
  glRotatef(60, 1, 0, 0);
  lit_torus(0.7f, 0.25f, 32, 12);
  glPopMatrix();
  lit_material4(GL_FRONT, GL_SPECULAR, 0, 0, 0, 1);
  lit_grid(-5, -4, 5, 4, -7, 20);
  return harness_finish(&h);
}
