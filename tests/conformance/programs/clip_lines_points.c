/* Lines and points against the frustum: lines crossing each side, the near
 * and the far plane in perspective (clipped colour interpolated), lines
 * from inside to behind the eye, points just inside and just outside each
 * plane (a point is kept or dropped whole, §2.12). */
// conformance-class: lines
// conformance-case: 64x64 sides
// conformance-case: 128x96 sides
// conformance-case: 64x64 depth
// conformance-case: 96x96 points
#include <math.h>

#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 5);
  glMatrixMode(GL_MODELVIEW);
  if (harness_variant(&h, "sides")) {
    glTranslatef(0, 0, -2);
    glBegin(GL_LINES);
    for (int k = 0; k < 16; ++k) {
      float a = k * 6.2831853f / 16 + 0.1f;
      glColor3f(1, 1, 1);
      glVertex3f(0.3f * cosf(a), 0.3f * sinf(a), 0);
      glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0);
      glVertex3f(5 * cosf(a), 5 * sinf(a), 0.5f);
    }
    glColor3f(1, 0, 0); /* entirely outside: nothing */
    glVertex3f(-5, 3, 0), glVertex3f(-3, 5, 0);
    glEnd();
  } else if (harness_variant(&h, "depth")) {
    glBegin(GL_LINES);
    for (int k = 0; k < 10; ++k) {
      float x = -0.8f + k * 0.17f;
      glColor3f(1, 0, 0), glVertex3f(x, -0.7f, -0.3f);    /* before near */
      glColor3f(0, 1, 0), glVertex3f(x * 2, 0.9f, -7.0f); /* beyond far */
    }
    glColor3f(1, 1, 0); /* from inside to behind the eye */
    glVertex3f(0.2f, 0.2f, -2), glVertex3f(-0.5f, 0.6f, 3);
    glVertex3f(-0.2f, 0.3f, -2), glVertex3f(0.6f, -0.5f, 1);
    glEnd();
  } else {
    glBegin(GL_POINTS);
    for (int k = 0; k < 21; ++k) {
      float d = -0.1f + k * 0.01f; /* across the plane x = -w at w = 2 */
      float z = -2;
      glColor3f(1, 0, 0), glVertex3f(-2 - d, -1 + k * 0.1f, z);
      glColor3f(0, 1, 0), glVertex3f(2 + d, -1 + k * 0.1f, z);
      glColor3f(0, 0, 1), glVertex3f(-1 + k * 0.1f, -2 - d, z);
      glColor3f(1, 1, 0), glVertex3f(-1 + k * 0.1f, 2 + d, z);
      glColor3f(1, 1, 1), glVertex3f(-0.5f + k * 0.05f, 0, -1 - d);    /* near */
      glColor3f(0, 1, 1), glVertex3f(-0.5f + k * 0.05f, 0.5f, -5 - d); /* far */
    }
    glEnd();
  }
  return harness_finish(&h);
}
