/* glColorMask per channel: overlapping triangles drawn with red, green,
 * blue or alpha writes disabled; alpha is read back too (the PNG keeps
 * it), so a masked alpha shows. Also glClear under a colour mask. */
// conformance-class: filled
// conformance-case: 64x64 red_off
// conformance-case: 64x64 green_off
// conformance-case: 64x64 blue_off
// conformance-case: 64x64 alpha_off
// conformance-case: 96x96 all_off
// conformance-case: 96x96 clear
#include "harness.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  GLboolean r = !harness_variant(&h, "red_off"), g = !harness_variant(&h, "green_off"),
            b = !harness_variant(&h, "blue_off"), a = !harness_variant(&h, "alpha_off");
  if (harness_variant(&h, "all_off")) r = g = b = a = GL_FALSE;
  if (harness_variant(&h, "clear")) {
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClearColor(1, 1, 0, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(h.width / 4, h.height / 4, h.width / 2, h.height / 2);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  glColorMask(r, g, b, a);
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 1), glVertex2f(-0.9f, -0.9f);
  glColor4f(0, 1, 0, 0.25f), glVertex2f(0.9f, -0.9f);
  glColor4f(0, 0, 1, 0.75f), glVertex2f(0, 0.9f);
  glColor4f(1, 1, 1, 0), glVertex2f(-0.9f, 0.9f);
  glColor4f(1, 1, 1, 0), glVertex2f(-0.2f, 0.9f);
  glColor4f(1, 1, 0, 1), glVertex2f(-0.9f, 0.2f);
  glEnd();
  return harness_finish(&h);
}
