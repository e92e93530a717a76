/* Legal but extreme lighting parameters (no GL error: colours, positions
 * and directions have no range; spec 2.1 §2.14.2): negative and huge light
 * and material colours (the sums clamp per §2.14.6), a light at 1e30 and
 * one with w = −1 and w = 1e−20, a non-unit spot direction and an exponent
 * of 128, huge attenuation, a huge global ambient, shininess and exponent
 * at the upper limit, and legal NaNs where the equation does not read them
 * (the spot exponent and direction of a light that is not a spot, the
 * attenuation of a directional light, the position of a disabled light) or
 * where they only act as booleans (LOCAL_VIEWER = NaN is true).
 *
 * Left out: NaN in a term the equation uses. The spec leaves the result
 * unspecified (§2.1.1); llvmpipe's min/max clamp turns a NaN colour into 1
 * (and the whole pixel white), Candela's clamp into 0. The light at 1e30 is
 * beyond the 2^32 the spec asks floats to hold; d² overflows to infinity in
 * float, as in Mesa, and the light adds its ambient term only. */
// conformance-class: filled
// conformance-case: 64x64 colours
// conformance-case: 128x96 colours
// conformance-case: 96x96 positions
// conformance-case: 128x96 spot
// conformance-case: 96x96 attenuation
// conformance-case: 96x96 nan
#include <math.h>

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
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 128);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  if (harness_variant(&h, "colours")) {
    lit_light4(GL_LIGHT0, GL_DIFFUSE, -0.5f, 2.5f, 0.3f, 1);
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 1e6f, -1e6f, 0.5f, 1);
    lit_light4(GL_LIGHT1, GL_POSITION, 1, -0.2f, 0.1f, 0);
    lit_light4(GL_LIGHT1, GL_AMBIENT, -0.1f, 0.2f, -3, 1);
    lit_material4(GL_FRONT, GL_EMISSION, -0.2f, 0.1f, 0.4f, 1);
    lit_model_ambient(-1, 0.5f, 2, 1);
  } else if (harness_variant(&h, "positions")) {
    lit_light4(GL_LIGHT0, GL_POSITION, 1e30f, 1e30f, 1e30f, 1); /* very far, unattenuated */
    lit_light4(GL_LIGHT1, GL_POSITION, 1, -1, 2, -1);           /* the point (-1, 1, -2) */
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.4f, 0.9f, 1);
    glEnable(GL_LIGHT2);
    lit_light4(GL_LIGHT2, GL_POSITION, 1e-20f, 0, 1e-20f, 1e-20f); /* the point (1, 0, 1) */
    lit_light4(GL_LIGHT2, GL_DIFFUSE, 0.9f, 0.3f, 0.1f, 1);
  } else if (harness_variant(&h, "spot")) {
    lit_light4(GL_LIGHT1, GL_POSITION, 0, 0, 0, 1);
    lit_light4(GL_LIGHT1, GL_SPOT_DIRECTION, 0, 0, -50, 0); /* not unit */
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90);
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.9f, 0.4f, 1);
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 90);
    lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1, -1, -1.5f, 0);
  } else if (harness_variant(&h, "attenuation")) {
    lit_light4(GL_LIGHT1, GL_POSITION, 1, 1, -3, 1);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1e30f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 1e30f);
    lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, -3, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f); /* ~100 / d²: saturates */
    lit_model_ambient(1e30f, 0, 0, 1);
  } else { /* nan */
    const float n = nanf("");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, n); /* not a spot: unused */
    lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, n, n, n, 0);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, n); /* directional: unused */
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, n);
    lit_light4(GL_LIGHT1, GL_POSITION, 1, 0, 0.5f, 0);
    lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.6f, 0.3f, 1);
    lit_light4(GL_LIGHT5, GL_POSITION, n, n, n, n); /* disabled */
    lit_light4(GL_LIGHT5, GL_DIFFUSE, n, n, n, n);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, n);
  }
  lit_sphere(-0.7f, 0.1f, -4, 0.9f, 32, 20);
  lit_sphere(1.2f, -0.3f, -3.5f, 0.6f, 24, 16);
  lit_grid(-4, -3, 4, 3, -7, 16);
  return harness_finish(&h);
}
