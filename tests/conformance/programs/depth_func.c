/* glDepthFunc with each of the eight functions: a sloped reference surface
 * is drawn first, then a surface crossing it and a quad exactly coplanar
 * with it (tests EQUAL/LEQUAL/GEQUAL on identical depths: both sides must
 * interpolate depth the same way), then a far and a near bar. The coplanar
 * quad repeats the reference's vertices: a different quad in the same plane
 * would round its depths differently, which the spec leaves free. */
// conformance-class: filled
// conformance-case: 64x64 NEVER
// conformance-case: 64x64 LESS
// conformance-case: 64x64 EQUAL
// conformance-case: 64x64 LEQUAL
// conformance-case: 64x64 GREATER
// conformance-case: 64x64 NOTEQUAL
// conformance-case: 64x64 GEQUAL
// conformance-case: 64x64 ALWAYS
// conformance-case: 128x96 LEQUAL
// conformance-case: 128x96 disabled
// conformance-case: 256x256 LESS
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glBegin(GL_QUADS); /* reference: z from -0.6 (left) to 0.6 (right) */
  glColor3f(0.3f, 0.3f, 0.3f);
  glVertex3f(-0.9f, -0.9f, -0.6f), glVertex3f(0.9f, -0.9f, 0.6f);
  glVertex3f(0.9f, 0.9f, 0.6f), glVertex3f(-0.9f, 0.9f, -0.6f);
  glEnd();
  static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  static const char* names[8] = {"NEVER",   "LESS",     "EQUAL",  "LEQUAL",
                                 "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
  for (int i = 0; i < 8; ++i)
    if (harness_variant(&h, names[i])) glDepthFunc(funcs[i]);
  if (harness_variant(&h, "disabled")) glDisable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  /* crossing: z from 0.5 (left) to -0.5 (right) */
  glColor3f(1, 0.3f, 0.1f);
  glVertex3f(-0.8f, -0.2f, 0.5f), glVertex3f(0.8f, -0.2f, -0.5f);
  glVertex3f(0.8f, 0.2f, -0.5f), glVertex3f(-0.8f, 0.2f, 0.5f);
  glColor3f(0.1f, 1, 0.3f); /* the reference's own vertices again: identical depths
                               (invariance, spec appendix A), so EQUAL passes exactly */
  glVertex3f(-0.9f, -0.9f, -0.6f), glVertex3f(0.9f, -0.9f, 0.6f);
  glVertex3f(0.9f, 0.9f, 0.6f), glVertex3f(-0.9f, 0.9f, -0.6f);
  glColor3f(0.2f, 0.4f, 1); /* far bar and near bar */
  glVertex3f(-0.7f, -0.8f, 0.95f), glVertex3f(-0.3f, -0.8f, 0.95f);
  glVertex3f(-0.3f, -0.4f, 0.95f), glVertex3f(-0.7f, -0.4f, 0.95f);
  glColor3f(1, 1, 0.2f);
  glVertex3f(0.3f, -0.8f, -0.95f), glVertex3f(0.7f, -0.8f, -0.95f);
  glVertex3f(0.7f, -0.4f, -0.95f), glVertex3f(0.3f, -0.4f, -0.95f);
  glEnd();
  return harness_finish(&h);
}
