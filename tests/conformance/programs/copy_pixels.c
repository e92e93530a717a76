/* glCopyPixels: a scene of triangles copied to the raster position (set by
 * glRasterPos and glWindowPos), with overlapping source and destination
 * (read before written), destinations cut by the window edges, integer zooms and mirrors ("zoom"),
 * through the scissor and colour mask ("state"), and depth copies that later primitives are tested
 * against ("depth"). Sources outside the window are left out: their values are undefined (spec
 * §4.3.2, §4.3.3); llvmpipe draws them black, Candela draws no fragment for them (its gl tests). */
// conformance-class: exact
// conformance-case: 64x64
// conformance-case: 96x72 zoom
// conformance-case: 80x64 state
// conformance-case: 72x72 depth
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos (GL 1.4) */
#include "pixel_image.h"

static void draw_scene(const Harness* h, float z) {
  const float w = (float)h->width, ht = (float)h->height;
  glBegin(GL_TRIANGLES);
  glColor3f(0.9f, 0.3f, 0.2f);
  glVertex3f(2, 2, z);
  glColor3f(0.2f, 0.9f, 0.3f);
  glVertex3f(w * 0.45f, 3, -z);
  glColor3f(0.3f, 0.2f, 0.9f);
  glVertex3f(w * 0.2f, ht * 0.4f, z);
  glColor3f(0.9f, 0.9f, 0.2f);
  glVertex3f(w * 0.3f, ht * 0.1f, -z);
  glVertex3f(w * 0.5f, ht * 0.35f, z);
  glVertex3f(w * 0.1f, ht * 0.45f, z);
  glEnd();
}

static void copy_default(const Harness* h) {
  glRasterPos2f(h->width * 0.5f + 0.3f, 2.2f);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_COLOR);
  /* Overlapping: the copy shifted by a few pixels onto itself. */
  glWindowPos2i(5, h->height / 2 - 8);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_COLOR);
  /* Destinations hanging off the top and right edges. */
  glWindowPos2i(h->width - 12, h->height / 2 + 2);
  glCopyPixels(0, 0, 20, 16, GL_COLOR);
  glWindowPos2i(4, h->height - 6);
  glCopyPixels(h->width / 2, 3, 20, 12, GL_COLOR);
}

static void copy_zoomed(const Harness* h) {
  const float zooms[][2] = {{2, 2}, {-1, 1}, {1, -2}, {-3, -1}, {3, 1}};
  const int x[] = {h->width / 2, h->width / 2 - 1, 4, h->width - 2, 2};
  const int y[] = {2, h->height / 2, h->height - 2, h->height - 3, h->height / 2 + 2};
  for (int i = 0; i < 5; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glWindowPos2i(x[i], y[i]);
    glCopyPixels(3, 3, 12, 9, GL_COLOR);
  }
  glPixelZoom(1, 1);
}

static void copy_state(const Harness* h) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(h->width / 2 + 4, 6, h->width / 3, h->height - 12);
  glWindowPos2i(h->width / 2, 0);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_COLOR);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glWindowPos2i(0, h->height / 2);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_COLOR);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void copy_depth(const Harness* h) {
  /* The scene's depth copied up and right (in the raster colour, depth
   * test ALWAYS so it is written), then a flat quad at depth 0.5 drawn
   * over everything shows where the copied depths are nearer. */
  glColor3f(0.5f, 0.5f, 0.5f);
  glDepthFunc(GL_ALWAYS);
  glWindowPos2i(h->width / 2, h->height / 2);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_DEPTH);
  glPixelZoom(1, -1);
  glWindowPos2i(0, h->height);
  glCopyPixels(0, 0, h->width / 2, h->height / 2, GL_DEPTH);
  glPixelZoom(1, 1);
  glDepthFunc(GL_LESS);
  glBegin(GL_QUADS);
  glColor3f(0.1f, 0.6f, 0.8f);
  glVertex3f(0, 0, 0.0f);
  glVertex3f((float)h->width, 0, 0.0f);
  glVertex3f((float)h->width, (float)h->height, 0.0f);
  glVertex3f(0, (float)h->height, 0.0f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  pixel_window_projection(&h);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  draw_scene(&h, 0.6f);
  if (harness_variant(&h, "zoom"))
    copy_zoomed(&h);
  else if (harness_variant(&h, "state"))
    copy_state(&h);
  else if (harness_variant(&h, "depth"))
    copy_depth(&h);
  else
    copy_default(&h);
  return harness_finish(&h);
}
