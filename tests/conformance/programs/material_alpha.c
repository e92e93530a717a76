/* The lit alpha (spec 2.1 §2.14.1: the alpha of a lit colour is the diffuse
 * material's alpha, whatever the lights do): diffuse alphas per object read
 * back in the alpha channel, the back material's alpha under two-sided
 * lighting, the alpha of the current colour under GL_COLOR_MATERIAL with
 * DIFFUSE (tracked) and AMBIENT (not tracked), and alphas outside [0, 1]
 * (clamped). */
// conformance-class: filled
// conformance-case: 64x64 materials
// conformance-case: 128x96 materials
// conformance-case: 96x96 color_material
// conformance-case: 128x128 two_side
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1.5f, 0);
  lit_light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.1f);
  lit_material4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 0.9f);
  lit_material4(GL_FRONT_AND_BACK, GL_EMISSION, 0.1f, 0.1f, 0.1f, 0.05f);
  if (harness_variant(&h, "materials")) {
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 0.25f);
    lit_sphere(-1.2f, 0.4f, -4, 0.6f, 20, 12);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 0.75f);
    lit_sphere(0, 0.4f, -4, 0.6f, 20, 12);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 3);
    lit_sphere(1.2f, 0.4f, -4, 0.6f, 20, 12);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.5f, 0.8f, -1);
    lit_grid(-2, -1.5f, 2, -0.3f, -4, 6);
  } else if (harness_variant(&h, "color_material")) {
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.3f, 0.9f, 0.3f, 0.4f);
    lit_sphere(-0.8f, 0, -4, 0.7f, 20, 12);
    glColorMaterial(GL_FRONT, GL_AMBIENT); /* diffuse alpha 0.4 stays */
    glColor4f(0.9f, 0.3f, 0.3f, 0.9f);
    lit_sphere(0.8f, 0, -4, 0.7f, 20, 12);
  } else { /* two_side */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    lit_material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.2f, 0.3f);
    lit_material4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.8f, 0.6f);
    glPushMatrix();
    glTranslatef(0, 0, -4.5f);
    glRotatef(-70, 1, 0, 0);
    const GLdouble plane[4] = {0, 0, -1, 0}; /* the lower half of the tube: its inside shows */
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    lit_torus(1.2f, 0.45f, 40, 16);
    glPopMatrix();
  }
  return harness_finish(&h);
}
