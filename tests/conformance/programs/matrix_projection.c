/* glFrustum and glOrtho: symmetric and off-centre frusta, an ortho with
 * reversed axes (flips the image) and depth, a cube drawn in perspective with
 * depth test so the projection's depth mapping matters. */
// conformance-class: filled
// conformance-case: 64x64 frustum
// conformance-case: 128x96 frustum
// conformance-case: 128x96 off_centre
// conformance-case: 96x96 ortho_flipped
// conformance-case: 96x96 ortho_deep
#include "harness.h"

static void cube(void) {
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    for (int k = 0; k < 4; ++k) {
      const float* p = v[faces[f][k]];
      glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], (f + 1) / 6.0f);
      glVertex3fv(p);
    }
  }
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  double aspect = (double)h.width / h.height;
  if (harness_variant(&h, "frustum"))
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1, 20);
  else if (harness_variant(&h, "off_centre"))
    glFrustum(-0.2, 0.9, -0.7, 0.3, 1.5, 8);
  else if (harness_variant(&h, "ortho_flipped"))
    glOrtho(3, -3, 3, -3, 1, 20); /* x and y reversed */
  else
    glOrtho(-2.5, 2.5, -2.5, 2.5, -100, 100);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -5);
  glRotatef(30, 1, 0, 0);
  glRotatef(40, 0, 1, 0);
  cube();
  glTranslatef(1.2f, 0.4f, 0.6f);
  glScalef(0.5f, 0.5f, 0.5f);
  cube();
  return harness_finish(&h);
}
