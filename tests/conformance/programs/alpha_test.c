/* glAlphaFunc with GL_ALPHA_TEST: horizontal alpha ramps (smooth-shaded
 * quads, alpha 0 to 1) tested with each of the eight functions against
 * three references, one row per function; a variant combines the alpha
 * test with the depth test (a fragment the alpha test discards writes no
 * depth) and one with blending. */
// conformance-class: exact
// conformance-case: 128x128
// conformance-case: 128x128 depth
// conformance-case: 96x64 blend
#include "harness.h"

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void ramp(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glColor4f(1, 0.2f, 0.2f, 0), glVertex3f(x0, y0, z);
  glColor4f(0.2f, 1, 0.2f, 1), glVertex3f(x1, y0, z);
  glColor4f(0.2f, 0.2f, 1, 1), glVertex3f(x1, y1, z);
  glColor4f(1, 1, 0.2f, 0), glVertex3f(x0, y1, z);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  if (harness_variant(&h, "depth")) {
    glEnable(GL_DEPTH_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    ramp(-0.9f, -0.9f, 0.9f, 0.9f, 0.2f); /* in front, right half only passes */
    glDisable(GL_ALPHA_TEST);
    glColor4f(1, 1, 1, 1);
    glRectf(-0.8f, -0.5f, 0.8f, 0.5f); /* z = 0, behind: shows only where no depth was written */
    return harness_finish(&h);
  }
  if (harness_variant(&h, "blend")) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glAlphaFunc(GL_GEQUAL, 0.25f);
    ramp(-0.9f, -0.9f, 0.9f, 0.9f, 0);
    return harness_finish(&h);
  }
  const float refs[3] = {0.25f, 0.5f, 1.0f};
  for (int f = 0; f < 8; ++f)
    for (int r = 0; r < 3; ++r) {
      glAlphaFunc(kFuncs[f], refs[r]);
      const float y0 = -1 + (float)(f * 3 + r) * 2 / 24;
      ramp(-0.95f, y0, 0.95f, y0 + 2.0f / 24 * 0.8f, 0);
    }
  return harness_finish(&h);
}
