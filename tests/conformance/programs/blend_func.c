/* glBlendFunc with every source × destination factor pair (table 4.2: the
 * 15 factors, constant colours and GL_SRC_ALPHA_SATURATE included), one
 * cell each, over a backdrop whose colour and alpha vary from cell to cell;
 * the variants change the equation (glBlendEquation: subtract, reverse
 * subtract, min, max), blend RGB and alpha separately
 * (glBlendFuncSeparate, glBlendEquationSeparate), and blend smooth-shaded
 * triangles. Alpha is written, so factors of destination alpha show. */
// conformance-class: exact
// conformance-case: 150x150
// conformance-case: 150x150 subtract
// conformance-case: 150x150 reverse_subtract
// conformance-case: 150x150 min_max
// conformance-case: 150x150 separate
// conformance-case: 96x96 smooth
#define GL_GLEXT_PROTOTYPES 1 /* glBlendEquation, glBlendColor (GL 1.4 / imaging) */
#include "harness.h"

static const GLenum kFactors[15] = {GL_ZERO,
                                    GL_ONE,
                                    GL_SRC_COLOR,
                                    GL_ONE_MINUS_SRC_COLOR,
                                    GL_DST_COLOR,
                                    GL_ONE_MINUS_DST_COLOR,
                                    GL_SRC_ALPHA,
                                    GL_ONE_MINUS_SRC_ALPHA,
                                    GL_DST_ALPHA,
                                    GL_ONE_MINUS_DST_ALPHA,
                                    GL_CONSTANT_COLOR,
                                    GL_ONE_MINUS_CONSTANT_COLOR,
                                    GL_CONSTANT_ALPHA,
                                    GL_ONE_MINUS_CONSTANT_ALPHA,
                                    GL_SRC_ALPHA_SATURATE};

static void cell(int i, int j, float r, float g, float b, float a) {
  const float x0 = -1 + (float)i * 2 / 15, y0 = -1 + (float)j * 2 / 15, d = 2.0f / 15;
  glColor4f(r, g, b, a);
  glRectf(x0, y0, x0 + d, y0 + d);
}

static void backdrop(void) {
  glDisable(GL_BLEND);
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j)
      cell(i, j, (float)i / 14, (float)j / 14, 0.5f + 0.03f * (float)((i * 7 + j) % 15),
           (float)((i * 3 + j * 5) % 15) / 14);
}

static void blended_grid(void) {
  glEnable(GL_BLEND);
  glBlendColor(0.2f, 0.7f, 0.4f, 0.6f);
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j) {
      glBlendFunc(kFactors[i], kFactors[j]);
      cell(i, j, 0.9f - 0.05f * (float)j, 0.3f + 0.04f * (float)i, 0.6f, 0.15f + 0.05f * (float)j);
    }
  glDisable(GL_BLEND);
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  glClearColor(0.25f, 0.25f, 0.25f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (harness_variant(&h, "smooth")) {
    backdrop();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int k = 0; k < 3; ++k) {
      glBegin(GL_TRIANGLES);
      glColor4f(1, 0, 0, 0.2f + 0.3f * k), glVertex2f(-0.9f + 0.3f * k, -0.9f);
      glColor4f(0, 1, 0, 0.9f), glVertex2f(0.9f, -0.5f + 0.4f * k);
      glColor4f(0, 0, 1, 0.0f), glVertex2f(-0.2f, 0.9f - 0.2f * k);
      glEnd();
      glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_COLOR);
    }
    return harness_finish(&h);
  }
  backdrop();
  if (harness_variant(&h, "subtract")) glBlendEquation(GL_FUNC_SUBTRACT);
  if (harness_variant(&h, "reverse_subtract")) glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  if (harness_variant(&h, "min_max")) glBlendEquationSeparate(GL_MIN, GL_MAX);
  if (harness_variant(&h, "separate")) {
    glEnable(GL_BLEND);
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 15; ++j) {
        glBlendFuncSeparate(kFactors[i], kFactors[j], kFactors[j], kFactors[(i + 4) % 15]);
        glBlendEquationSeparate(i % 2 ? GL_FUNC_ADD : GL_FUNC_REVERSE_SUBTRACT,
                                j % 2 ? GL_FUNC_SUBTRACT : GL_FUNC_ADD);
        cell(i, j, 0.8f, 0.5f, 0.3f + 0.04f * (float)j, 0.1f + 0.06f * (float)i);
      }
    return harness_finish(&h);
  }
  blended_grid();
  return harness_finish(&h);
}
