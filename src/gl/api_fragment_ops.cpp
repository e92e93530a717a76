// The state of the per-fragment operations beyond the depth test (spec 1.5
// §4.1.4–§4.1.10): glAlphaFunc, glStencilFunc, glStencilOp, glStencilMask,
// glBlendFunc(Separate), glBlendEquation(Separate), glBlendColor,
// glLogicOp. The operations themselves are pipeline/fragment_ops.hpp.
// Clamping and storage follow Mesa (OSMesa probe): the alpha reference and
// the blend colour are clamped to [0, 1], the stencil reference to the
// stencil buffer's range when set, the masks are stored as given.
#include <algorithm>

#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

bool is_compare_func(GLenum func) {
  return func >= GL_NEVER && func <= GL_ALWAYS;
}

float clamp_unit(float v) {
  return v >= 1.0f ? 1.0f : (v > 0.0f ? v : 0.0f);  // NaN → 0
}

void alpha_func(Context& c, GLenum func, GLfloat reference) {
  if (reject_inside_begin_end(c)) return;
  if (!is_compare_func(func)) return record_error(c, GL_INVALID_ENUM);
  c.state.color_buffer.alpha_func = func;
  c.state.color_buffer.alpha_reference = clamp_unit(reference);
}

void stencil_func(Context& c, GLenum func, GLint reference, GLuint mask) {
  if (reject_inside_begin_end(c)) return;
  if (!is_compare_func(func)) return record_error(c, GL_INVALID_ENUM);
  const GLint top = c.config.stencil_bits > 0 ? (1 << c.config.stencil_bits) - 1 : 0;
  c.state.stencil.func = func;
  c.state.stencil.reference = std::clamp(reference, 0, top);
  c.state.stencil.value_mask = mask;
}

bool is_stencil_op(GLenum op) {
  switch (op) {
    case GL_KEEP:
    case GL_ZERO:
    case GL_REPLACE:
    case GL_INCR:
    case GL_DECR:
    case GL_INVERT:
    case GL_INCR_WRAP:
    case GL_DECR_WRAP:
      return true;
    default:
      return false;
  }
}

void stencil_op(Context& c, GLenum fail, GLenum depth_fail, GLenum depth_pass) {
  if (reject_inside_begin_end(c)) return;
  if (!is_stencil_op(fail) || !is_stencil_op(depth_fail) || !is_stencil_op(depth_pass))
    return record_error(c, GL_INVALID_ENUM);
  c.state.stencil.fail = fail;
  c.state.stencil.depth_fail = depth_fail;
  c.state.stencil.depth_pass = depth_pass;
}

// Table 4.2's factors; GL_SRC_ALPHA_SATURATE is a destination factor too
// since GL 1.4 (and in Mesa).
bool is_blend_factor(GLenum factor) {
  switch (factor) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_CONSTANT_COLOR:
    case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA:
    case GL_ONE_MINUS_CONSTANT_ALPHA:
    case GL_SRC_ALPHA_SATURATE:
      return true;
    default:
      return false;
  }
}

void blend_func(Context& c, GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  if (reject_inside_begin_end(c)) return;
  if (!is_blend_factor(src_rgb) || !is_blend_factor(dst_rgb) || !is_blend_factor(src_alpha) ||
      !is_blend_factor(dst_alpha))
    return record_error(c, GL_INVALID_ENUM);
  ColorBufferState& b = c.state.color_buffer;
  b.blend_src_rgb = src_rgb;
  b.blend_dst_rgb = dst_rgb;
  b.blend_src_alpha = src_alpha;
  b.blend_dst_alpha = dst_alpha;
}

bool is_blend_equation(GLenum mode) {
  return mode == GL_FUNC_ADD || mode == GL_FUNC_SUBTRACT || mode == GL_FUNC_REVERSE_SUBTRACT ||
         mode == GL_MIN || mode == GL_MAX;
}

void blend_equation(Context& c, GLenum rgb, GLenum alpha) {
  if (reject_inside_begin_end(c)) return;
  if (!is_blend_equation(rgb) || !is_blend_equation(alpha)) return record_error(c, GL_INVALID_ENUM);
  c.state.color_buffer.blend_equation_rgb = rgb;
  c.state.color_buffer.blend_equation_alpha = alpha;
}

void blend_color(Context& c, Vec4 color) {
  if (reject_inside_begin_end(c)) return;
  c.state.color_buffer.blend_color = {clamp_unit(color.x), clamp_unit(color.y), clamp_unit(color.z),
                                      clamp_unit(color.w)};
}

void logic_op(Context& c, GLenum op) {
  if (reject_inside_begin_end(c)) return;
  if (op < GL_CLEAR || op > GL_SET) return record_error(c, GL_INVALID_ENUM);
  c.state.color_buffer.logic_op = op;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glAlphaFunc(GLenum func, GLclampf ref) {
  submit([=](Context& c) { alpha_func(c, func, ref); });
}
void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  submit([=](Context& c) { stencil_func(c, func, ref, mask); });
}
void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  submit([=](Context& c) { stencil_op(c, fail, zfail, zpass); });
}
void glStencilMask(GLuint mask) {
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.stencil.write_mask = mask;
  });
}
void glBlendFunc(GLenum sfactor, GLenum dfactor) {
  submit([=](Context& c) { blend_func(c, sfactor, dfactor, sfactor, dfactor); });
}
void glBlendFuncSeparate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
  submit([=](Context& c) { blend_func(c, src_rgb, dst_rgb, src_alpha, dst_alpha); });
}
void glBlendEquation(GLenum mode) {
  submit([=](Context& c) { blend_equation(c, mode, mode); });
}
void glBlendEquationSeparate(GLenum rgb, GLenum alpha) {
  submit([=](Context& c) { blend_equation(c, rgb, alpha); });
}
void glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  submit([=](Context& c) { blend_color(c, {red, green, blue, alpha}); });
}
void glLogicOp(GLenum opcode) {
  submit([=](Context& c) { logic_op(c, opcode); });
}

}  // extern "C"
