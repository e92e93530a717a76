/* Ambient terms only (spec 2.1 §2.14.1: a_cm·a_cs + Σ att·spot·a_cm·a_cli):
 * the global ambient alone (no light enabled), lights with only an ambient
 * colour (directional, and positional with attenuation and a spot cone, which
 * scale the ambient term too), and black everything but emission. */
// conformance-class: filled
// conformance-case: 64x64 global
// conformance-case: 128x96 global
// conformance-case: 96x96 lights
// conformance-case: 128x128 attenuated
// conformance-case: 96x96 spot
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  lit_material4(GL_FRONT, GL_AMBIENT, 0.8f, 0.6f, 0.4f, 1);
  if (harness_variant(&h, "global")) {
    lit_model_ambient(0.5f, 0.7f, 0.9f, 1);
  } else {
    lit_model_ambient(0, 0, 0, 1);
    for (int i = 0; i < 3; ++i) {
      const GLenum l = GL_LIGHT0 + (GLenum)i;
      glEnable(l);
      lit_light4(l, GL_DIFFUSE, 0, 0, 0, 1);
      lit_light4(l, GL_SPECULAR, 0, 0, 0, 1);
      lit_light4(l, GL_AMBIENT, i == 0 ? 0.5f : 0.1f, i == 1 ? 0.5f : 0.1f, i == 2 ? 0.5f : 0.1f,
                 1);
      if (harness_variant(&h, "attenuated")) {
        lit_light4(l, GL_POSITION, -1.0f + i, 0.5f, -3, 1);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.3f * (float)(i + 1));
      } else if (harness_variant(&h, "spot")) {
        lit_light4(l, GL_POSITION, -1.0f + i, 0, 0, 1);
        lit_light4(l, GL_SPOT_DIRECTION, 0, 0, -1, 0);
        glLightf(l, GL_SPOT_CUTOFF, 10.0f + 5 * (float)i);
        glLightf(l, GL_SPOT_EXPONENT, 4);
      }
    }
  }
  lit_sphere(-0.8f, 0, -4, 0.9f, 24, 16);
  lit_grid(-4, -3, 4, 3, -7, 16);
  lit_material4(GL_FRONT, GL_AMBIENT, 0, 0, 0, 1);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0, 0, 0, 1);
  lit_material4(GL_FRONT, GL_EMISSION, 0.2f, 0.4f, 0.3f, 1);
  lit_sphere(1.1f, 0.3f, -4, 0.6f, 16, 12);
  return harness_finish(&h);
}
