/* One positional light (w ≠ 0) alone, no attenuation (spec 2.1 §2.14.1: VP
 * from the vertex to the light, so the lit side turns over the sphere): a
 * light near the sphere, far away, given with w = 2 (the point is xyz / w),
 * inside the sphere (every outward normal faces away: ambient only), and
 * between the sphere and the grid. */
// conformance-class: filled
// conformance-case: 64x64 near
// conformance-case: 128x128 near
// conformance-case: 128x96 far
// conformance-case: 96x96 w2
// conformance-case: 96x96 inside
// conformance-case: 160x120 between
#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_material4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 30);
  if (harness_variant(&h, "far"))
    lit_light4(GL_LIGHT0, GL_POSITION, 30, 20, 40, 1);
  else if (harness_variant(&h, "w2"))
    lit_light4(GL_LIGHT0, GL_POSITION, 3, 2, -2, 2); /* the point (1.5, 1, -1) */
  else if (harness_variant(&h, "inside"))
    lit_light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, -4, 1);
  else if (harness_variant(&h, "between"))
    lit_light4(GL_LIGHT0, GL_POSITION, 1.5f, 0.5f, -5.8f, 1);
  else
    lit_light4(GL_LIGHT0, GL_POSITION, 1.5f, 1, -2, 1);
  lit_sphere(0, 0, -4, 1.2f, 32, 20);
  lit_material4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.3f, 1);
  lit_grid(-4, -3, 4, 3, -7, 16);
  return harness_finish(&h);
}
