/* glViewport and glDepthRange: several viewports in one frame (partly
 * outside the window, negative origin, larger than the window), and depth
 * ranges (narrow, reversed) that decide which of two crossing quads wins the
 * depth test. */
// conformance-class: filled
// conformance-case: 64x64 viewports
// conformance-case: 128x100 viewports
// conformance-case: 64x64 depth_range
// conformance-case: 128x100 depth_reversed
#include "harness.h"

static void scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex3f(-0.9f, -0.9f, -0.5f);
  glColor3f(0, 1, 0), glVertex3f(0.9f, -0.8f, 0.5f);
  glColor3f(0, 0, 1), glVertex3f(0, 0.9f, 0);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  int w = h.width, hh = h.height;
  if (harness_variant(&h, "viewports")) {
    glViewport(0, 0, w / 2, hh / 2);
    scene();
    glViewport(w / 2, hh / 2, w, hh); /* extends past the window */
    scene();
    glViewport(-w / 4, hh / 2, w / 2, hh / 2); /* negative origin */
    scene();
    glViewport(w / 2 + 3, 5, w / 3, hh / 5);
    scene();
    return harness_finish(&h);
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  /* quad A slopes from near to far across x, quad B the other way */
  if (harness_variant(&h, "depth_reversed")) glDepthRange(1, 0);
  glColor3f(1, 0.5f, 0);
  glBegin(GL_QUADS);
  glVertex3f(-0.9f, -0.5f, -0.9f), glVertex3f(0.9f, -0.5f, 0.9f);
  glVertex3f(0.9f, 0.5f, 0.9f), glVertex3f(-0.9f, 0.5f, -0.9f);
  glEnd();
  if (harness_variant(&h, "depth_range")) glDepthRange(0.4, 0.6); /* B squeezed to the middle */
  glColor3f(0, 0.5f, 1);
  glBegin(GL_QUADS);
  glVertex3f(-0.9f, -0.8f, 0.9f), glVertex3f(0.9f, -0.8f, -0.9f);
  glVertex3f(0.9f, 0.8f, -0.9f), glVertex3f(-0.9f, 0.8f, 0.9f);
  glEnd();
  return harness_finish(&h);
}
