/* Motion blur with the accumulation buffer: the fan turns frame by frame
 * and each frame decays the sum (glAccum(GL_MULT, 0.6)) before adding
 * itself (glAccum(GL_ACCUM, 0.4)), so the trail fades. "add": the sum is
 * darkened with glAccum(GL_ADD, -0.1) and then brightened back by 0.15
 * before the return; "load": frames replace the sum (GL_LOAD) every
 * fourth frame and the result is returned twice, at 0.5 through a scissor
 * box, then at 1 through another. */
// conformance-class: filled
// conformance-case: 64x64
// conformance-case: 96x80 add
// conformance-case: 80x64 load
#include <math.h>
#include <stdlib.h>

#include "accum_scene.h"

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  accum_begin(&h);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (int frame = 0; frame < 10; ++frame) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    accum_frustum(&h, 0.0f, 0.0f, 0.0f, 0.0f, 5.0f);
    glTranslatef(0.15f * (float)frame - 0.7f, 0.0f, 0.0f);
    accum_draw_scene(7.0f * (float)frame);
    if (harness_variant(&h, "load") && frame % 4 == 0) {
      glAccum(GL_LOAD, 0.7f);
    } else {
      glAccum(GL_MULT, 0.6f);
      glAccum(GL_ACCUM, 0.4f);
    }
  }
  if (harness_variant(&h, "add")) {
    glAccum(GL_ADD, -0.1f);
    glAccum(GL_ADD, 0.15f);
  }
  if (harness_variant(&h, "load")) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(h.width / 4, h.height / 4, h.width / 2, h.height / 2);
    glAccum(GL_RETURN, 0.5f);
    glScissor(0, 0, h.width / 4, h.height);
    glEnable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
  } else {
    glAccum(GL_RETURN, 1.0f);
  }
  return harness_finish(&h);
}
