/* glCullFace (FRONT, BACK, FRONT_AND_BACK) with glFrontFace (CCW, CW): a
 * grid of triangles and quads of both windings; each variant culls a
 * different set. Culling uses the window-space winding, so a mirrored
 * modelview and a flipped viewport-like projection flip it too. */
// conformance-class: filled
// conformance-case: 64x64 back_ccw
// conformance-case: 64x64 back_cw
// conformance-case: 64x64 front_ccw
// conformance-case: 64x64 front_cw
// conformance-case: 64x64 both_ccw
// conformance-case: 128x96 off_ccw
#include <string.h>

#include "harness.h"

static void pair(float x, float y) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.2f, 0.2f); /* counter-clockwise */
  glVertex2f(x, y), glVertex2f(x + 0.35f, y), glVertex2f(x + 0.1f, y + 0.35f);
  glColor3f(0.2f, 0.4f, 1); /* clockwise */
  glVertex2f(x + 0.4f, y + 0.05f), glVertex2f(x + 0.15f, y + 0.4f), glVertex2f(x + 0.45f, y + 0.4f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(0.2f, 1, 0.2f); /* ccw */
  glVertex2f(x, y + 0.45f), glVertex2f(x + 0.2f, y + 0.45f), glVertex2f(x + 0.2f, y + 0.65f),
      glVertex2f(x, y + 0.65f);
  glColor3f(1, 1, 0.2f); /* cw */
  glVertex2f(x + 0.25f, y + 0.45f), glVertex2f(x + 0.25f, y + 0.65f),
      glVertex2f(x + 0.45f, y + 0.65f), glVertex2f(x + 0.45f, y + 0.45f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (strncmp(h.variant, "back", 4) == 0) glCullFace(GL_BACK), glEnable(GL_CULL_FACE);
  if (strncmp(h.variant, "front", 5) == 0) glCullFace(GL_FRONT), glEnable(GL_CULL_FACE);
  if (strncmp(h.variant, "both", 4) == 0) glCullFace(GL_FRONT_AND_BACK), glEnable(GL_CULL_FACE);
  glFrontFace(strstr(h.variant, "_cw") ? GL_CW : GL_CCW);
  pair(-0.95f, 0.05f);
  glPushMatrix();
  glScalef(-1, 1, 1); /* mirrored: windings swap */
  pair(-0.95f, 0.05f);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, 1, -1, -1, 1); /* y flipped by the projection: windings swap */
  glMatrixMode(GL_MODELVIEW);
  pair(-0.95f, 0.05f);
  glScalef(-1, 1, 1);
  pair(-0.95f, 0.05f);
  return harness_finish(&h);
}
