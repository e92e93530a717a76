/* Clipping at the near and far planes in perspective, with the depth test:
 * triangles that cross z = -near (some vertices behind the near plane but in
 * front of the eye), cross the far plane, and span both; a strip of quads
 * receding through the far plane, and an ortho case where near/far clip z. */
// conformance-class: filled
// conformance-case: 64x64 near
// conformance-case: 64x64 far
// conformance-case: 128x96 both
// conformance-case: 96x96 ortho
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  int ortho = harness_variant(&h, "ortho");
  if (ortho)
    glOrtho(-2, 2, -2, 2, 1, 3);
  else
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 6);
  glMatrixMode(GL_MODELVIEW);
  if (harness_variant(&h, "near") || harness_variant(&h, "both") || ortho) {
    glBegin(GL_TRIANGLES); /* crosses z = -1: two vertices at z = -0.5 */
    glColor3f(1, 0, 0), glVertex3f(-0.4f, -0.4f, -0.5f);
    glColor3f(0, 1, 0), glVertex3f(0.4f, -0.3f, -0.5f);
    glColor3f(0, 0, 1), glVertex3f(0.0f, 0.5f, -2.5f);
    glColor3f(1, 1, 0), glVertex3f(-1.0f, 0.5f, -0.2f); /* one vertex in front */
    glColor3f(0, 1, 1), glVertex3f(-1.2f, -0.8f, -3.0f);
    glColor3f(1, 0, 1), glVertex3f(0.5f, 0.8f, -3.0f);
    glEnd();
  }
  if (harness_variant(&h, "far") || harness_variant(&h, "both") || ortho) {
    glBegin(GL_QUAD_STRIP); /* a floor receding through z = -6 */
    for (int k = 0; k <= 8; ++k) {
      float z = -1.5f - k * 1.0f;
      glColor3f(k / 8.0f, 0.5f, 1 - k / 8.0f);
      glVertex3f(-1.5f, -0.8f, z);
      glVertex3f(1.5f, -0.8f, z);
    }
    glEnd();
    glBegin(GL_TRIANGLES); /* spans near to beyond far */
    glColor3f(1, 1, 1), glVertex3f(0.2f, -0.2f, -0.3f);
    glColor3f(0.5f, 0, 0), glVertex3f(2.0f, 1.5f, -9.0f);
    glColor3f(0, 0.5f, 0), glVertex3f(-2.0f, 2.0f, -8.0f);
    glEnd();
  }
  return harness_finish(&h);
}
