/* Vertices near the spot cone's boundary (spec 2.1 §2.14.1: a vertex is lit
 * when −VP·ŝ ≥ cos(cutoff), so one on the boundary is inside): the light
 * sits on the axis of a fan of vertices placed at angles just inside, on
 * and just outside the cutoff, for several cutoffs and with exponent 0 and
 * 2 (variant cNxE: cutoff N, exponent E), and a directional spot (w = 0: the same factor over the
 * whole object, as Mesa computes it) just inside and just outside its cone. */
// conformance-class: filled
// conformance-case: 96x96 c10
// conformance-case: 128x128 c25
// conformance-case: 128x96 c60
// conformance-case: 96x96 c89
// conformance-case: 128x128 c25x2
// conformance-case: 96x96 dirin
// conformance-case: 96x96 dirout
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"
#include "lit_mesh.h"

/* Rings of vertices on the plane z = -5 at angles (seen from the light at
 * the origin) cutoff − 1°, − 0.01°, + 0.01°, + 1°, joined as quad strips. */
static void rings(float cutoff) {
  const float offsets[] = {-3.0f, -1.0f, -0.01f, 0.0f, 0.01f, 1.0f, 3.0f};
  const int count = (int)(sizeof offsets / sizeof offsets[0]);
  glNormal3f(0, 0, 1);
  for (int r = 0; r + 1 < count; ++r) {
    const double a0 = (cutoff + offsets[r]) * LIT_PI / 180,
                 a1 = (cutoff + offsets[r + 1]) * LIT_PI / 180;
    const double r0 = 5 * tan(a0 < 1.5 ? a0 : 1.5), r1 = 5 * tan(a1 < 1.5 ? a1 : 1.5);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 48; ++i) {
      const double u = 2 * LIT_PI * i / 48;
      glVertex3f((float)(r1 * cos(u)), (float)(r1 * sin(u)), -5);
      glVertex3f((float)(r0 * cos(u)), (float)(r0 * sin(u)), -5);
    }
    glEnd();
  }
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  lit_camera(h.width, h.height);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_model_ambient(0.1f, 0.1f, 0.1f, 1);
  if (strncmp(h.variant, "dir", 3) == 0) {
    /* ŝ at 30° from -VP = (0, 0, -1); cutoff 29.99 or 30.01. */
    lit_light4(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, (float)sin(LIT_PI / 6), 0, -(float)cos(LIT_PI / 6), 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, harness_variant(&h, "dirin") ? 30.01f : 29.99f);
    lit_sphere(0, 0, -4, 1.2f, 24, 16);
    lit_grid(-4, -3, 4, 3, -7, 8);
    return harness_finish(&h);
  }
  const float cutoff = (float)atof(h.variant + 1);
  const char* x = strchr(h.variant, 'x');
  lit_light4(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
  lit_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
  if (x) glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, (float)atof(x + 1));
  /* The rings fill the view at every cutoff: scale them into it. */
  const float s =
      (float)(2.0 /
              (5 * tan((cutoff + 3) * LIT_PI / 180 < 1.5 ? (cutoff + 3) * LIT_PI / 180 : 1.5)));
  glScalef(s, s, 1);
  rings(cutoff);
  return harness_finish(&h);
}
