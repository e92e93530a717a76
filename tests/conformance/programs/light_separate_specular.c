/* GL_LIGHT_MODEL_COLOR_CONTROL (GL 1.2, spec 2.1 §2.14.1 and §3.9): with
 * SEPARATE_SPECULAR_COLOR the specular sum goes to the secondary colour,
 * interpolated on its own and added after texturing; with SINGLE_COLOR it is
 * in the primary colour. Without texturing the two only differ through
 * clamping: bright diffuse plus a highlight, saturated colours, smooth and
 * flat shading. */
// conformance-class: filled
// conformance-case: 64x64 separate
// conformance-case: 64x64 single
// conformance-case: 128x128 separate
// conformance-case: 128x128 single
// conformance-case: 128x96 separate_flat
// conformance-case: 160x120 separate_bright
#include <string.h>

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
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, strncmp(h.variant, "separate", 8) == 0
                                                  ? GL_SEPARATE_SPECULAR_COLOR
                                                  : GL_SINGLE_COLOR);
  if (strstr(h.variant, "flat")) glShadeModel(GL_FLAT);
  const float bright = strstr(h.variant, "bright") ? 1.5f : 0.8f;
  lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, 1, 0);
  lit_light4(GL_LIGHT0, GL_DIFFUSE, bright, bright * 0.5f, 0.2f, 1);
  lit_light4(GL_LIGHT1, GL_POSITION, 1.5f, -0.5f, -2, 1);
  lit_light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.3f, bright, 1);
  lit_light4(GL_LIGHT1, GL_SPECULAR, 0.2f, 1, 0.6f, 1);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.5f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 12);
  lit_sphere(-0.6f, 0.2f, -4, 1, 32, 20);
  glPushMatrix();
  glTranslatef(1.2f, -0.5f, -4);
  glRotatef(70, 1, 0.3f, 0);
  lit_torus(0.5f, 0.2f, 32, 12);
  glPopMatrix();
  lit_grid(-4, -3, 4, 3, -7, 12);
  return harness_finish(&h);
}
