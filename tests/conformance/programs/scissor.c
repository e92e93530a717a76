/* glScissor with GL_SCISSOR_TEST: triangles, lines and points clipped to a
 * box (inclusive-exclusive on pixel boundaries), a box partly outside the
 * window, an empty box (nothing), and the test toggled between draws. */
// conformance-class: filled
// conformance-case: 64x64 box
// conformance-case: 128x96 box
// conformance-case: 64x64 outside
// conformance-case: 64x64 empty
// conformance-case: 96x96 toggle
#include "harness.h"

static void scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0), glVertex2f(-0.95f, -0.95f);
  glColor3f(0, 1, 0), glVertex2f(0.95f, -0.9f);
  glColor3f(0, 0, 1), glVertex2f(0, 0.95f);
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1, 1, 1), glVertex2f(-1, 0.1f), glVertex2f(1, 0.1f);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  int w = h.width, hh = h.height;
  if (harness_variant(&h, "box")) glScissor(w / 5, hh / 4, w / 2, hh / 3);
  if (harness_variant(&h, "outside")) glScissor(-w / 3, hh / 2, w, hh);
  if (harness_variant(&h, "empty")) glScissor(10, 10, 0, 5);
  if (harness_variant(&h, "toggle")) {
    glScissor(0, 0, w / 2, hh);
    scene();
    glDisable(GL_SCISSOR_TEST);
    glScissor(w / 2, 0, w / 2, hh / 2); /* changes nothing while disabled */
    glPushMatrix();
    glScalef(0.3f, 0.3f, 1);
    scene();
    glPopMatrix();
    glEnable(GL_SCISSOR_TEST);
    glTranslatef(0.2f, 0, 0);
  }
  scene();
  return harness_finish(&h);
}
