/* Local viewer against infinite viewer (spec 2.1 §2.14.1: the half vector
 * uses the unit vector to the eye (0, 0, 0) with LOCAL_VIEWER true, (0, 0, 1)
 * otherwise): specular highlights on a wide grid and spheres off the axis,
 * with a directional and a positional light, at shininess 5 and 60. */
// conformance-class: filled
// conformance-case: 64x64 local
// conformance-case: 64x64 infinite
// conformance-case: 128x128 local
// conformance-case: 128x128 infinite
// conformance-case: 160x120 local_point
// conformance-case: 160x120 infinite_point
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
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, strncmp(h.variant, "local", 5) == 0);
  if (strstr(h.variant, "point"))
    lit_light4(GL_LIGHT0, GL_POSITION, -1, 1, -1, 1);
  else
    lit_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1, 0);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.5f, 1);
  lit_material4(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 5);
  glPushMatrix();
  glRotatef(-60, 1, 0, 0);
  lit_grid(-4, -1, 4, 8, -1.5f, 32);
  glPopMatrix();
  glMaterialf(GL_FRONT, GL_SHININESS, 60);
  lit_sphere(-1.5f, 0.6f, -4, 0.6f, 24, 16);
  lit_sphere(1.4f, 0.5f, -3.5f, 0.6f, 24, 16);
  lit_sphere(0, 0.3f, -5, 0.7f, 24, 16);
  return harness_finish(&h);
}
