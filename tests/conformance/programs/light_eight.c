/* All eight lights at once (GL_MAX_LIGHTS = 8), of every kind and colour,
 * around a sphere and a torus; then with a subset disabled (lights 0, 2, 5
 * off: the enabled ones need not be contiguous). */
// conformance-class: filled
// conformance-case: 64x64 all
// conformance-case: 128x128 all
// conformance-case: 256x256 all
// conformance-case: 128x96 subset
#include <math.h>

#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  lit_model_ambient(0.02f, 0.02f, 0.02f, 1);
  for (int i = 0; i < 8; ++i) {
    const GLenum l = GL_LIGHT0 + (GLenum)i;
    const float a = (float)(2 * LIT_PI * i / 8);
    const float r = 0.3f + 0.1f * (float)(i % 3), g = 0.2f + 0.1f * (float)((i + 1) % 4),
                b = 0.25f + 0.08f * (float)((i + 2) % 5);
    lit_light4(l, GL_DIFFUSE, r, g, b, 1);
    lit_light4(l, GL_SPECULAR, g, b, r, 1);
    lit_light4(l, GL_AMBIENT, 0.02f, 0.02f, 0.02f, 1);
    lit_light4(l, GL_POSITION, 3 * cosf(a), 3 * sinf(a), i % 2 ? -1.0f : 1.0f, i % 3 ? 1.0f : 0.0f);
    if (i % 4 == 1) {
      lit_light4(l, GL_SPOT_DIRECTION, -cosf(a), -sinf(a), -1.5f, 0);
      glLightf(l, GL_SPOT_CUTOFF, 40);
      glLightf(l, GL_SPOT_EXPONENT, 2);
    }
    if (i % 3 == 2) glLightf(l, GL_LINEAR_ATTENUATION, 0.1f);
    if (!harness_variant(&h, "subset") || (i != 0 && i != 2 && i != 5)) glEnable(l);
  }
  lit_material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 25);
  lit_sphere(-0.7f, 0, -4, 0.9f, 32, 20);
  glPushMatrix();
  glTranslatef(1.2f, 0.3f, -4.5f);
  glRotatef(-50, 0, 1, 0);
  lit_torus(0.6f, 0.22f, 32, 12);
  glPopMatrix();
  lit_grid(-5, -4, 5, 4, -7, 12);
  return harness_finish(&h);
}
