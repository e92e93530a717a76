/* Depth of field with the accumulation buffer, as the Red Book's dof: the
 * eye moves over a small disc while the frustum keeps the plane at the
 * focal distance fixed, so objects there stay sharp and the others blur;
 * the subpixel jitter antialiases too. Focus on the fan at distance 5
 * (default) or on the near quad at 3 ("near"); "wide" a larger aperture
 * over more passes. */
// conformance-class: filled
// conformance-case: 80x64
// conformance-case: 96x96 near
// conformance-case: 64x64 wide
#include <math.h>
#include <stdlib.h>

#include "accum_scene.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  accum_begin(&h);
  const int passes = harness_variant(&h, "wide") ? 12 : 8;
  const float aperture = harness_variant(&h, "wide") ? 0.25f : 0.1f;
  const float focus = harness_variant(&h, "near") ? 3.0f : 5.0f;
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int k = 0; k < passes; ++k) {
    float dx, dy;
    accum_jitter(k, passes, &dx, &dy);
    const float a = 6.2831853f * (float)k / (float)passes;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    accum_frustum(&h, dx * 0.5f, dy * 0.5f, aperture * cosf(a), aperture * sinf(a), focus);
    accum_draw_scene(-20.0f);
    glAccum(GL_ACCUM, 1.0f / (float)passes);
  }
  glAccum(GL_RETURN, 1.0f);
  return harness_finish(&h);
}
