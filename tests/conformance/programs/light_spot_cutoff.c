/* A spotlight's cutoff (spec 2.1 §2.14.1: spot_i = 0 when −VP·ŝ < cos
 * cutoff, 1 when the cutoff is 180): cutoff 0 (only the exact axis), 5, 30,
 * 45, 90 (a half space) and 180 (no spot), aimed at a finely tessellated
 * grid so the cone's edge crosses many vertices. */
// conformance-class: filled
// conformance-case: 64x64 c0
// conformance-case: 96x96 c5
// conformance-case: 128x128 c30
// conformance-case: 128x96 c45
// conformance-case: 128x128 c90
// conformance-case: 96x96 c180
#include <stdlib.h>

#include "harness.h"
#include "lit_mesh.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_model_ambient(0.1f, 0.1f, 0.1f, 1);
  lit_light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.3f, -2, 1);
  lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, -0.1f, -0.2f, -1, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, (float)atof(h.variant + 1));
  lit_grid(-3, -2.5f, 3, 2.5f, -6, 40);
  lit_sphere(-0.6f, 0.2f, -4.5f, 0.6f, 24, 16);
  return harness_finish(&h);
}
