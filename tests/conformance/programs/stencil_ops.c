/* The stencil buffer: shapes written with each glStencilOp action
 * (replace, incr, decr, invert, the wrapping ones, zero, keep) under each
 * comparison, then the buffer made visible by drawing one colour per
 * stencil value with glStencilFunc(GL_EQUAL, v, ~0); variants exercise
 * the value and write masks, the depth-fail and depth-pass actions with
 * the depth test, a scissored masked glClear of the stencil, and the
 * classic use: a stencilled window through which a scene shows. */
// conformance-class: exact
// conformance-case: 96x96
// conformance-case: 96x96 funcs
// conformance-case: 96x96 masks
// conformance-case: 96x96 depth
// conformance-case: 80x60 clear
// conformance-case: 128x96 window
#include "harness.h"

/* Colours stencil values 0 … 15 (and everything above 15 white). */
static void show_stencil(void) {
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glDisable(GL_DEPTH_TEST);
  for (int v = 0; v < 17; ++v) {
    if (v < 16)
      glStencilFunc(GL_EQUAL, v, 0xFF);
    else
      glStencilFunc(GL_LESS, 15, 0xFF);
    glColor3f((v & 1) ? 1.0f : 0.2f * (float)(v & 6), (v & 2) ? 0.9f : 0.1f * (float)v,
              (v & 4) ? 1.0f : 0.05f * (float)v);
    glRectf(-1, -1, 1, 1);
  }
}

static void tri(float x, float y, float s) {
  glBegin(GL_TRIANGLES);
  glVertex2f(x, y), glVertex2f(x + s, y), glVertex2f(x + s * 0.5f, y + s);
  glEnd();
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0, 0, 0, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  if (harness_variant(&h, "funcs")) {
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    glStencilFunc(GL_ALWAYS, 4, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glRectf(-1, 0, 1, 1); /* top half 4, bottom 0 */
    for (int f = 0; f < 8; ++f) {
      glStencilFunc(funcs[f], 4, 0xFF);
      glStencilOp(GL_INCR, GL_KEEP, GL_DECR);
      const float x = -1 + f * 0.25f;
      glRectf(x, -0.9f, x + 0.2f, 0.9f);
    }
  } else if (harness_variant(&h, "masks")) {
    glStencilFunc(GL_ALWAYS, 0xFF, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0x05);
    glRectf(-0.9f, -0.9f, 0.2f, 0.2f); /* writes 5 */
    glStencilMask(0x0A);
    glRectf(-0.2f, -0.2f, 0.9f, 0.9f); /* writes 10 where 0, 15 in the overlap */
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, 0x4, 0x6); /* (ref & 6) == (s & 6): 4 matches 5, 15? no */
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    tri(-0.8f, -0.8f, 1.5f);
  } else if (harness_variant(&h, "depth")) {
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBegin(GL_QUADS); /* a depth ramp from z -1 (left) to 1 (right) */
    glVertex3f(-1, -1, -1), glVertex3f(1, -1, 1), glVertex3f(1, 1, 1), glVertex3f(-1, 1, -1);
    glEnd();
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 7, 0xFF);
    glRectf(-0.9f, -0.9f, 0.9f, -0.1f); /* z 0: depth-fails on the left, passes on the right */
    glStencilOp(GL_ZERO, GL_INVERT, GL_INCR_WRAP);
    glStencilFunc(GL_NOTEQUAL, 7, 0xFF);
    tri(-0.9f, -0.5f, 1.4f);
  } else if (harness_variant(&h, "clear")) {
    glStencilFunc(GL_ALWAYS, 9, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glRectf(-1, -1, 1, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 5, 40, 30);
    glStencilMask(0x0C);
    glClearStencil(0x06);
    glClear(GL_STENCIL_BUFFER_BIT); /* 9 = 1001 → (9 & ~C) | (6 & C) = 0101 = 5 */
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
  } else if (harness_variant(&h, "window")) {
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    tri(-0.7f, -0.7f, 1.4f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (int pass = 0; pass < 2; ++pass) {
      glStencilFunc(pass ? GL_NOTEQUAL : GL_EQUAL, 1, 0xFF);
      for (int k = 0; k < 6; ++k) {
        glColor3f(pass ? 0.2f : 1.0f, 0.15f * (float)k, pass ? 0.6f : 0.1f);
        const float x = -1 + k * 0.35f;
        glBegin(GL_TRIANGLES);
        glVertex2f(x, -1), glVertex2f(x + 0.5f, -1), glVertex2f(x + (pass ? 0.0f : 0.5f), 1);
        glEnd();
      }
    }
    return harness_finish(&h);
  } else {
    /* Overlapping shapes, each a different action. */
    glStencilFunc(GL_ALWAYS, 3, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glRectf(-0.9f, -0.9f, 0.1f, 0.1f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    for (int k = 0; k < 3; ++k) tri(-0.6f + 0.2f * k, -0.6f, 1.2f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    glRectf(-0.3f, -0.95f, 0.95f, -0.3f);
    glRectf(-0.3f, -0.95f, 0.95f, -0.5f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glRectf(0.5f, 0.5f, 0.95f, 0.95f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
    glRectf(0.6f, -0.2f, 0.95f, 0.4f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    glRectf(0.7f, 0.6f, 0.9f, 0.9f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glRectf(-0.5f, -0.5f, -0.3f, -0.3f);
  }
  show_stencil();
  return harness_finish(&h);
}
