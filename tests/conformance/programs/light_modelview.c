/* Light positions and spot directions go to eye space with the modelview
 * matrix at the time of glLight (spec 2.1 §2.14.2): a light fixed to the eye
 * (set under the identity), fixed in the world (set after the viewing
 * transform), fixed to the object (set inside the object's glPushMatrix),
 * one set under a different matrix and then left alone while the modelview
 * changes, a spot direction set under a rotation (only the 3×3 applies), and
 * a directional light under a non-uniform scale. */
// conformance-class: filled
// conformance-case: 64x64 eye
// conformance-case: 128x128 eye
// conformance-case: 128x96 world
// conformance-case: 128x128 object
// conformance-case: 96x96 stale
// conformance-case: 128x128 spot_rotated
// conformance-case: 96x96 scaled
#include "harness.h"
#include "lit_mesh.h"

static void viewing(void) {
  glTranslatef(0, 0, -5);
  glRotatef(35, 1, 0, 0);
  glRotatef(-40, 0, 1, 0);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 25);
  if (harness_variant(&h, "eye")) lit_light4(GL_LIGHT0, GL_POSITION, 1, 1, 0, 1);
  glPushMatrix();
  viewing();
  if (harness_variant(&h, "world")) lit_light4(GL_LIGHT0, GL_POSITION, 2, 1, 1, 1);
  if (harness_variant(&h, "stale")) {
    glPushMatrix();
    glRotatef(120, 0, 1, 0);
    glTranslatef(2, 0, 0);
    lit_light4(GL_LIGHT0, GL_POSITION, 0, 1, 0, 1);
    glPopMatrix();
    glRotatef(90, 0, 0, 1); /* does not move the light */
  }
  if (harness_variant(&h, "spot_rotated")) {
    glPushMatrix();
    glTranslatef(0, 2.5f, 0);
    glRotatef(-70, 1, 0, 0);
    lit_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
    glPopMatrix();
  }
  if (harness_variant(&h, "scaled")) {
    glPushMatrix();
    glScalef(3, 0.2f, 1);
    lit_light4(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    glPopMatrix();
  }
  for (int k = 0; k < 3; ++k) {
    glPushMatrix();
    glTranslatef(-1.5f + 1.5f * (float)k, 0, 0);
    glRotatef(50.0f * (float)k, 0, 1, 0);
    if (harness_variant(&h, "object") && k == 1) {
      /* Fixed to this object: it is lit from its own +x. */
      lit_light4(GL_LIGHT0, GL_POSITION, 1.5f, 0.5f, 0, 1);
    }
    lit_sphere(0, 0, 0, 0.6f, 20, 12);
    glPopMatrix();
  }
  glRotatef(-90, 1, 0, 0);
  lit_grid(-3, -3, 3, 3, -0.6f, 16);
  glPopMatrix();
  return harness_finish(&h);
}
