/* GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN: a strip that winds both ways (every
 * other triangle is reversed, §2.6.1) and a fan around a centre, with smooth
 * colours; also short strips/fans with fewer than 3 vertices (nothing). */
// conformance-class: filled
// conformance-case: 64x64 strip
// conformance-case: 64x64 fan
// conformance-case: 160x120 strip
// conformance-case: 160x120 fan
// conformance-case: 96x96 strip_cull
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  int fan = harness_variant(&h, "fan");
  if (harness_variant(&h, "strip_cull")) { /* a strip must stay all front-facing */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
  if (fan) {
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(0.05f, 0.02f);
    for (int k = 0; k <= 10; ++k) {
      float a = k * 6.2831853f / 12;
      glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), k / 10.0f);
      glVertex2f(0.9f * cosf(a), 0.85f * sinf(a));
    }
    glEnd();
  } else {
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k < 14; ++k) {
      float x = -0.95f + k * 0.14f;
      glColor3f(k / 13.0f, (k & 1) ? 1.0f : 0.2f, 1 - k / 13.0f);
      glVertex2f(x, (k & 1) ? -0.6f + 0.05f * k : 0.5f - 0.03f * k);
    }
    glEnd();
  }
  glBegin(fan ? GL_TRIANGLE_FAN : GL_TRIANGLE_STRIP); /* two vertices: nothing */
  glVertex2f(-1, -1);
  glVertex2f(1, 1);
  glEnd();
  return harness_finish(&h);
}
