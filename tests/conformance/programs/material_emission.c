/* Material emission (spec 2.1 §2.14.1: e_cm is added to every lit colour,
 * lights or not): emission alone with lighting on and no light, emission
 * plus diffuse and specular (the sum clamps at 1), emission on the back
 * material under two-sided lighting, negative emission (legal, darkens). */
// conformance-class: filled
// conformance-case: 64x64 alone
// conformance-case: 128x128 alone
// conformance-case: 96x96 sum
// conformance-case: 128x96 back
// conformance-case: 96x96 negative
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  if (!harness_variant(&h, "alone")) glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  if (harness_variant(&h, "back")) {
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit_material4(GL_BACK, GL_EMISSION, 0.1f, 0.4f, 0.6f, 1);
    glPushMatrix();
    glTranslatef(0, 0, -4);
    glRotatef(160, 0, 1, 0);
    lit_grid(-1.2f, -1, 1.2f, 1, 0, 6);
    glPopMatrix();
  }
  const float e = harness_variant(&h, "negative") ? -0.4f : 0.35f;
  lit_material4(GL_FRONT, GL_EMISSION, e, e * 0.5f, e * 0.2f, 1);
  lit_sphere(-0.9f, 0.3f, -4, 0.8f, 24, 16);
  lit_material4(GL_FRONT, GL_EMISSION, 0.1f, e, 0.2f, 1);
  lit_sphere(1.1f, -0.3f, -4, 0.7f, 24, 16);
  lit_material4(GL_FRONT, GL_EMISSION, 0, 0, 0, 1);
  lit_grid(-4, -3, 4, 3, -7, 8);
  return harness_finish(&h);
}
