/* Polygon coverage at pixel centres (§3.5.1, and the tie rule llvmpipe
 * uses): flat-coloured triangles and quads whose edges pass exactly through
 * pixel centres (horizontal, vertical, diagonal), a fan of triangles sharing
 * one centre vertex (each centre pixel is drawn exactly once: additive
 * overlap would show as a different colour, so the shared edges are drawn
 * in XOR-like alternating colours), sub-pixel triangles that cover one
 * centre or none, and the same shapes shifted by 1/256 pixel. Exact: no
 * pixel may differ. */
// conformance-class: exact
// conformance-case: 32x32
// conformance-case: 64x48
// conformance-case: 64x64 shifted
#include "harness.h"

static void tri(float ax, float ay, float bx, float by, float cx, float cy) {
  glVertex2f(ax, ay), glVertex2f(bx, by), glVertex2f(cx, cy);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  float d = harness_variant(&h, "shifted") ? 1.0f / 256 : 0.0f;
  glOrtho(-d, h.width - d, -d, h.height - d, -1, 1);
  glBegin(GL_TRIANGLES);
  /* a square of two triangles with every edge through pixel centres */
  glColor3f(1, 0, 0), tri(2.5f, 2.5f, 10.5f, 2.5f, 10.5f, 10.5f);
  glColor3f(0, 1, 0), tri(2.5f, 2.5f, 10.5f, 10.5f, 2.5f, 10.5f);
  /* a fan of 8 around a centre, alternating colours */
  static const float ring[9][2] = {{6, 0},   {6, 6},  {0, 6},  {-6, 6}, {-6, 0},
                                   {-6, -6}, {0, -6}, {6, -6}, {6, 0}};
  for (int k = 0; k < 8; ++k) {
    glColor3f(k & 1 ? 1.0f : 0.2f, 0.3f, k & 1 ? 0.2f : 1.0f);
    tri(20.5f, 8.5f, 20.5f + ring[k][0], 8.5f + ring[k][1], 20.5f + ring[k + 1][0],
        8.5f + ring[k + 1][1]);
  }
  /* slivers: thinner than a pixel, along centres and between them */
  glColor3f(1, 1, 0);
  tri(2.5f, 14.5f, 28.5f, 14.5f, 28.5f, 15.0f);
  tri(2.0f, 17.2f, 28.0f, 17.2f, 15.0f, 17.7f);
  /* tiny triangles: one covers the centre (5.5, 20.5), one no centre */
  glColor3f(0, 1, 1);
  tri(5.2f, 20.2f, 5.9f, 20.3f, 5.4f, 20.9f);
  tri(8.6f, 20.6f, 8.9f, 20.6f, 8.7f, 20.9f);
  /* steep and shallow edges through centres */
  glColor3f(1, 0, 1);
  tri(12.5f, 19.5f, 13.5f, 29.5f, 12.5f, 29.5f);
  tri(15.5f, 19.5f, 29.5f, 19.5f, 29.5f, 20.5f);
  glEnd();
  return harness_finish(&h);
}
