/* The state of the per-fragment operations (tables 6.19–6.21): initial
 * values, values after glAlphaFunc, glStencilFunc/Op/Mask, glBlendFunc,
 * glBlendFuncSeparate, glBlendEquation(Separate), glBlendColor, glLogicOp
 * (with out-of-range references and colours, clamped as Mesa clamps them),
 * glFog* and glFogCoord,
 * through glPushAttrib/glPopAttrib, and the errors of bad enums and of
 * calls between glBegin and glEnd. A text program. */
// conformance-class: text
// conformance-case: 16x16
#define GL_GLEXT_PROTOTYPES 1
#include "harness.h"

static FILE* out;

static void print_state(const char* label) {
  static const struct {
    const char* name;
    GLenum pname;
  } ints[] = {{"alpha_func", GL_ALPHA_TEST_FUNC},
              {"stencil_func", GL_STENCIL_FUNC},
              {"stencil_ref", GL_STENCIL_REF},
              {"stencil_value_mask", GL_STENCIL_VALUE_MASK},
              {"stencil_writemask", GL_STENCIL_WRITEMASK},
              {"stencil_fail", GL_STENCIL_FAIL},
              {"stencil_zfail", GL_STENCIL_PASS_DEPTH_FAIL},
              {"stencil_zpass", GL_STENCIL_PASS_DEPTH_PASS},
              {"stencil_bits", GL_STENCIL_BITS},
              {"blend_src", GL_BLEND_SRC},
              {"blend_dst", GL_BLEND_DST},
              {"blend_src_rgb", GL_BLEND_SRC_RGB},
              {"blend_dst_rgb", GL_BLEND_DST_RGB},
              {"blend_src_alpha", GL_BLEND_SRC_ALPHA},
              {"blend_dst_alpha", GL_BLEND_DST_ALPHA},
              {"blend_eq_rgb", GL_BLEND_EQUATION_RGB},
              {"blend_eq_alpha", GL_BLEND_EQUATION_ALPHA},
              {"logic_op", GL_LOGIC_OP_MODE},
              {"alpha_test", GL_ALPHA_TEST},
              {"blend", GL_BLEND},
              {"stencil_test", GL_STENCIL_TEST},
              {"logic_op_on", GL_COLOR_LOGIC_OP},
              {"dither", GL_DITHER},
              {"fog", GL_FOG},
              {"fog_mode", GL_FOG_MODE},
              {"fog_coord_src", GL_FOG_COORD_SRC}};
  fprintf(out, "%s:", label);
  for (unsigned i = 0; i < sizeof ints / sizeof ints[0]; ++i) {
    GLint v = 0;
    glGetIntegerv(ints[i].pname, &v);
    fprintf(out, " %s=%d", ints[i].name, v);
  }
  GLfloat f[4], ref, fog[4], fog_params[4];
  glGetFloatv(GL_BLEND_COLOR, f);
  glGetFloatv(GL_ALPHA_TEST_REF, &ref);
  glGetFloatv(GL_FOG_COLOR, fog);
  glGetFloatv(GL_FOG_DENSITY, &fog_params[0]);
  glGetFloatv(GL_FOG_START, &fog_params[1]);
  glGetFloatv(GL_FOG_END, &fog_params[2]);
  glGetFloatv(GL_CURRENT_FOG_COORD, &fog_params[3]);
  fprintf(out, " fog_color=%.4f,%.4f,%.4f,%.4f fog=%.3f,%.3f,%.3f coord=%.3f", fog[0], fog[1],
          fog[2], fog[3], fog_params[0], fog_params[1], fog_params[2], fog_params[3]);
  fprintf(out, " blend_color=%.4f,%.4f,%.4f,%.4f alpha_ref=%.4f error=0x%x\n", f[0], f[1], f[2],
          f[3], ref, glGetError());
}

int main(int argc, char** argv) {
  Harness h;
  harness_parse(&h, argc, argv);
  harness_begin(&h);
  out = harness_open_text(&h);
  print_state("initial");
  glAlphaFunc(GL_GEQUAL, 0.3f);
  glStencilFunc(GL_NOTEQUAL, 77, 0x3C);
  glStencilOp(GL_INCR_WRAP, GL_DECR, GL_INVERT);
  glStencilMask(0x1F0);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_CONSTANT_COLOR);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
  glLogicOp(GL_NAND);
  glEnable(GL_ALPHA_TEST);
  glEnable(GL_BLEND);
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_COLOR_LOGIC_OP);
  glDisable(GL_DITHER);
  print_state("set");
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glBlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ONE, GL_SRC_ALPHA_SATURATE);
  glBlendEquationSeparate(GL_MIN, GL_MAX);
  glStencilFunc(GL_LESS, 1000, 0xFFFFFFFF);
  glAlphaFunc(GL_LESS, -2.0f);
  glBlendColor(3, -1, 0.5f, 2);
  print_state("separate");
  glPopAttrib();
  print_state("popped");
  glStencilFunc(GL_LESS, -4, 0);
  print_state("negative ref");
  glAlphaFunc(GL_FRONT, 0.5f);
  print_state("bad alpha func");
  glStencilFunc(GL_ZERO, 0, 0);
  print_state("bad stencil func");
  glStencilOp(GL_KEEP, GL_ALWAYS, GL_KEEP);
  print_state("bad stencil op");
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_LESS);
  print_state("bad blend factor");
  glBlendEquation(GL_LOGIC_OP);
  print_state("bad blend equation");
  glLogicOp(GL_COPY + 100);
  print_state("bad logic op");
  glBegin(GL_TRIANGLES);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnd();
  print_state("inside begin");
  const GLfloat fog_color[4] = {1.5f, 0.25f, -1, 0.5f};
  const GLint fog_color_i[4] = {0x7FFFFFFF, 0x3FFFFFFF, 0, -0x7FFFFFFF};
  glFogfv(GL_FOG_COLOR, fog_color);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, -2);
  glFogf(GL_FOG_END, 30);
  glFogf(GL_FOG_DENSITY, 0.25f);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogCoordf(7.5f);
  glEnable(GL_FOG);
  print_state("fog set");
  glFogiv(GL_FOG_COLOR, fog_color_i);
  print_state("fog color iv");
  glFogf(GL_FOG_DENSITY, -1);
  print_state("negative density");
  glFogi(GL_FOG_MODE, GL_LESS);
  print_state("bad fog mode");
  glFogf(GL_FOG_COLOR, 1);
  print_state("scalar fog color");
  glFogi(GL_FOG_COORD_SRC, GL_LINEAR);
  print_state("bad fog source");
  glPushAttrib(GL_FOG_BIT);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glDisable(GL_FOG);
  glPopAttrib();
  print_state("fog popped");
  fclose(out);
  harness_end(&h);
  return 0;
}
