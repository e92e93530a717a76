/* glPushMatrix/glPopMatrix on the modelview (depth 32) and projection (2)
 * stacks: nested pushes restore, an overflowing push and an underflowing pop
 * leave the current matrix unchanged (the error has no other effect), and
 * glMatrixMode selects which stack a push affects. */
// conformance-class: filled
// conformance-case: 64x64 nest
// conformance-case: 64x64 overflow
// conformance-case: 128x128 underflow
// conformance-case: 128x128 modes
#include "harness.h"

static void mark(float r, float g, float b) {
  glColor3f(r, g, b);
  glRectf(-0.1f, -0.1f, 0.1f, 0.1f);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  if (harness_variant(&h, "nest")) {
    for (int k = 0; k < 8; ++k) {
      glPushMatrix();
      glTranslatef(0.2f, 0.1f, 0);
      glRotatef(10, 0, 0, 1);
      mark(k / 7.0f, 1 - k / 7.0f, 0.5f);
    }
    for (int k = 0; k < 4; ++k) glPopMatrix();
    glTranslatef(0, -0.5f, 0);
    mark(1, 1, 1);
  } else if (harness_variant(&h, "overflow")) {
    glTranslatef(-0.9f, -0.9f, 0);
    for (int k = 0; k < 40; ++k) { /* 32 fit; the rest overflow */
      glPushMatrix();
      glTranslatef(0.05f, 0.05f, 0);
      mark(k < 31 ? 0.5f : 1.0f, k / 40.0f, 0.2f);
    }
    for (int k = 0; k < 40; ++k) glPopMatrix(); /* underflows at the end */
    mark(0, 1, 1);
  } else if (harness_variant(&h, "underflow")) {
    glTranslatef(0.5f, 0.5f, 0);
    glPopMatrix(); /* empty stack: the translation stays */
    mark(1, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glScalef(0.5f, 0.5f, 1);
    glMatrixMode(GL_MODELVIEW);
    mark(0, 1, 0);
  } else {
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1);
    glPushMatrix(); /* projection depth 2: overflow, scale stays */
    glScalef(0.5f, 0.5f, 1);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.5f, 0, 0);
    mark(1, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    mark(0, 1, 0);
    glPopMatrix(); /* modelview underflow: translation stays */
    glTranslatef(0, 0.5f, 0);
    mark(0, 0, 1);
  }
  return harness_finish(&h);
}
