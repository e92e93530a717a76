/* Changing glColor with GL_COLOR_MATERIAL on and off (spec 2.1 §2.14.3):
 * while enabled the tracked term follows every glColor; glDisable keeps the
 * last tracked colour as the material; glColor while disabled does not touch
 * the material; glEnable again takes the current colour at once (even with
 * no glColor after it); glMaterial of a tracked term while enabled is
 * ignored; glColorMaterial switching the mode while enabled. */
// conformance-class: filled
// conformance-case: 64x64 toggle
// conformance-case: 128x128 toggle
// conformance-case: 96x96 reenable
// conformance-case: 128x96 ignored
// conformance-case: 128x128 switch
#include "harness.h"
#include "lit_mesh.h"

static void row_sphere(int k) {
  lit_sphere(-1.8f + 1.2f * (float)(k % 4), k < 4 ? 0.6f : -0.6f, -4.5f, 0.5f, 16, 10);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  if (harness_variant(&h, "toggle")) {
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(1, 0, 0);
    row_sphere(0);
    glColor3f(0, 1, 0);
    row_sphere(1);
    glDisable(GL_COLOR_MATERIAL); /* diffuse stays green */
    glColor3f(0, 0, 1);
    row_sphere(2);
    lit_material4(GL_FRONT, GL_DIFFUSE, 1, 1, 0, 1);
    row_sphere(3);
    glEnable(GL_COLOR_MATERIAL); /* diffuse becomes blue at once */
    row_sphere(4);
    glColor3f(1, 0, 1);
    row_sphere(5);
  } else if (harness_variant(&h, "reenable")) {
    glColor3f(0.2f, 0.8f, 0.9f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    row_sphere(0); /* not enabled yet: default material */
    glEnable(GL_COLOR_MATERIAL);
    row_sphere(1);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(1, 1, 1);
    row_sphere(2);
    glColorMaterial(GL_FRONT, GL_EMISSION); /* while disabled: no latch */
    glEnable(GL_COLOR_MATERIAL);            /* emission white */
    glColor3f(0.3f, 0, 0);
    row_sphere(3);
    glDisable(GL_COLOR_MATERIAL);
    row_sphere(4);
  } else if (harness_variant(&h, "ignored")) {
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.6f, 0.1f);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0, 0, 1, 1);    /* ignored: tracked */
    lit_material4(GL_FRONT, GL_AMBIENT, 0.5f, 0, 0, 1); /* applies */
    row_sphere(0);
    glDisable(GL_COLOR_MATERIAL);
    row_sphere(1); /* diffuse (0.9, 0.6, 0.1), not blue */
    lit_material4(GL_FRONT, GL_DIFFUSE, 0, 0, 1, 1);
    row_sphere(2);
    lit_material4(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.9f, 0.3f, 1);
    row_sphere(3);
  } else { /* switch */
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.2f, 0.2f);
    row_sphere(0);
    glColorMaterial(GL_FRONT, GL_SPECULAR); /* diffuse keeps red, specular red */
    row_sphere(1);
    glColor3f(0.2f, 0.2f, 0.9f);
    row_sphere(2);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor3f(0.1f, 0.3f, 0.1f);
    row_sphere(3);
    glColorMaterial(GL_BACK, GL_AMBIENT);
    row_sphere(4);
    glColor3f(1, 1, 1);
    row_sphere(5);
  }
  lit_grid(-4, -3, 4, 3, -7, 8);
  return harness_finish(&h);
}
