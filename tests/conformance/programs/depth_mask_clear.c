/* glDepthMask and glClearDepth: with the mask off a surface is drawn but
 * leaves no depth, so a later farther surface still shows; glClear of the
 * depth buffer honours the mask (a masked clear keeps the old depth); a
 * clear depth of 0.5 lets only the near half through. */
// conformance-class: filled
// conformance-case: 64x64 mask_off
// conformance-case: 64x64 mask_on
// conformance-case: 128x96 masked_clear
// conformance-case: 128x96 clear_half
#include "harness.h"

static void bar(float x0, float x1, float z, float r, float g, float b) {
  glColor3f(r, g, b);
  glBegin(GL_QUADS);
  glVertex3f(x0, -0.9f, z), glVertex3f(x1, -0.9f, z), glVertex3f(x1, 0.9f, -z),
      glVertex3f(x0, 0.9f, -z);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClearDepth(harness_variant(&h, "clear_half") ? 0.5 : 1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  if (harness_variant(&h, "mask_off")) glDepthMask(GL_FALSE);
  bar(-0.8f, 0.4f, -0.5f, 1, 0.2f, 0.2f); /* near-ish, sloped */
  glDepthMask(GL_TRUE);
  if (harness_variant(&h, "masked_clear")) {
    glDepthMask(GL_FALSE);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT); /* no effect: depth writes masked */
    glDepthMask(GL_TRUE);
  }
  glBegin(GL_QUADS);
  /* a flat surface at z = -0.04 (depth 0.48): clear of the 0.5 clear depth,
   * so no pixel depends on how a tie rounds */
  glColor3f(0.2f, 1, 0.2f);
  glVertex3f(-0.4f, -0.6f, -0.04f), glVertex3f(0.9f, -0.6f, -0.04f), glVertex3f(0.9f, 0.6f, -0.04f),
      glVertex3f(-0.4f, 0.6f, -0.04f);
  glEnd();
  bar(0.0f, 0.8f, 0.7f, 0.3f, 0.3f, 1);
  return harness_finish(&h);
}
