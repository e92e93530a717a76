// Per-fragment and framebuffer state (spec §4.1–4.2): depth function and
// mask, colour mask, scissor box, clear values, glClear, draw/read buffer.
#include <algorithm>
#include <cmath>

#include "gl/api_accum.hpp"
#include "gl/dispatch.hpp"
#include "gl/render_mode.hpp"
#include "pipeline/fragment_display.hpp"

namespace candela::gl {
namespace {

void depth_func(Context& c, GLenum func) {
  if (reject_inside_begin_end(c)) return;
  if (func < GL_NEVER || func > GL_ALWAYS) return record_error(c, GL_INVALID_ENUM);
  c.state.depth.func = func;
}

void scissor(Context& c, GLint x, GLint y, GLsizei width, GLsizei height) {
  if (reject_inside_begin_end(c)) return;
  if (width < 0 || height < 0) return record_error(c, GL_INVALID_VALUE);
  c.state.scissor.x = x;
  c.state.scissor.y = y;
  c.state.scissor.width = width;
  c.state.scissor.height = height;
}

float clamp_unit(float v) {
  return v >= 1.0f ? 1.0f : (v > 0.0f ? v : 0.0f);  // NaN → 0
}

// The window rectangle glClear and draws touch: the scissor box when
// scissoring (spec §4.2.3), then the buffer. Computed in 64 bits so that
// x + width cannot overflow.
raster::PixelRect clear_rect(const Context& c) {
  raster::PixelRect bounds = c.framebuffer.bounds();
  if (!c.state.scissor.test) return bounds;
  const ScissorState& s = c.state.scissor;
  auto clamp_to = [](int64_t v, int lo, int hi) {
    return static_cast<int>(std::clamp<int64_t>(v, lo, hi));
  };
  raster::PixelRect box{
      clamp_to(s.x, bounds.x_begin, bounds.x_end),
      clamp_to(s.y, bounds.y_begin, bounds.y_end),
      clamp_to(int64_t{s.x} + s.width, bounds.x_begin, bounds.x_end),
      clamp_to(int64_t{s.y} + s.height, bounds.y_begin, bounds.y_end),
  };
  return raster::intersect(box, bounds);
}

constexpr GLbitfield kClearBits =
    GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;

void clear(Context& c, GLbitfield mask) {
  if (reject_inside_begin_end(c)) return;
  if (mask & ~kClearBits) return record_error(c, GL_INVALID_VALUE);
  if (c.render_mode.mode != GL_RENDER) return;  // nothing is drawn (§5.2, §5.3), as Mesa
  if (mask & GL_ACCUM_BUFFER_BIT) clear_accum(c);
  pipeline::ClearRequest request;
  request.color = (mask & GL_COLOR_BUFFER_BIT) && c.state.color_buffer.draw_buffer != GL_NONE;
  request.depth = (mask & GL_DEPTH_BUFFER_BIT) && c.framebuffer.depth.bits > 0;
  request.stencil = (mask & GL_STENCIL_BUFFER_BIT) && c.framebuffer.stencil.bits > 0;
  // (The accumulation buffer, context-owned, is cleared above: gl/api_accum.hpp.)
  if (!request.color && !request.depth && !request.stencil) return;
  // Mesa keeps the clear colour as given and clamps it for fixed-point
  // buffers only: a float buffer is cleared to (2, −1, …) if asked.
  Vec4 value = c.state.color_buffer.clear_value;
  if (!pipeline::is_float_format(c.framebuffer.color.format))
    value = {clamp_unit(value.x), clamp_unit(value.y), clamp_unit(value.z), clamp_unit(value.w)};
  // With GL_FRAMEBUFFER_SRGB the clear colour is encoded like a fragment's
  // (OSMesa probe of an sRGB framebuffer object: 0.5 clears to 188).
  if (c.framebuffer.color.srgb && c.state.color_buffer.framebuffer_srgb)
    value = pipeline::encode_srgb_color(value);
  request.color_value = value;
  request.depth_value = c.state.depth.clear_value;
  request.color_mask = c.state.color_buffer.mask;
  request.depth_mask = c.state.depth.mask;
  request.stencil_value = c.state.stencil.clear_value;
  request.stencil_mask = c.state.stencil.write_mask;
  request.rect = clear_rect(c);
  if (request.rect.empty()) return;
  c.pipeline.clear(request, c.framebuffer);
}

// Candela has one colour buffer (single-buffered, like Mesa's OSMesa
// visual): every name that includes the front-left buffer addresses it.
// Mesa also accepts the back-buffer names; AUXi and the right buffers,
// which this visual lacks, are GL_INVALID_OPERATION (spec §4.2.1).
GLenum check_color_buffer(GLenum mode) {
  switch (mode) {
    case GL_NONE:
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK:
      return GL_NO_ERROR;
    case GL_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
    case GL_AUX0:
    case GL_AUX1:
    case GL_AUX2:
    case GL_AUX3:
      return GL_INVALID_OPERATION;
    default:
      return GL_INVALID_ENUM;
  }
}

void draw_buffer(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (GLenum error = check_color_buffer(mode)) return record_error(c, error);
  c.state.color_buffer.draw_buffer = mode;
}

void read_buffer(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (GLenum error = check_color_buffer(mode)) return record_error(c, error);
  c.state.pixel.read_buffer = mode;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glDepthFunc(GLenum func) {
  submit([=](Context& c) { depth_func(c, func); });
}
void glDepthMask(GLboolean flag) {
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.depth.mask = flag != GL_FALSE;
  });
}
void glColorMask(GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha) {
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.color_buffer.mask = {!!red, !!green, !!blue, !!alpha};
  });
}
void glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  submit([=](Context& c) { scissor(c, x, y, width, height); });
}
void glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  // Stored unclamped (NaN as 0); glGet reports it clamped, as Mesa.
  auto finite = [](float v) { return std::isnan(v) ? 0.0f : v; };
  candela::Vec4 value{finite(red), finite(green), finite(blue), finite(alpha)};
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.color_buffer.clear_value = value;
  });
}
void glClearDepth(GLclampd depth) {
  double value = depth >= 1.0 ? 1.0 : (depth > 0.0 ? depth : 0.0);
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.depth.clear_value = value;
  });
}
// Stored for the stencil and accumulation issues (glClear does not clear
// those buffers yet). Mesa keeps the stencil value as given.
void glClearStencil(GLint s) {
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.stencil.clear_value = s;
  });
}
void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  auto clamp = [](float v) { return v >= 1.0f ? 1.0f : (v > -1.0f ? v : -1.0f); };  // NaN → -1
  candela::Vec4 value{clamp(red), clamp(green), clamp(blue), clamp(alpha)};
  submit([=](Context& c) {
    if (!reject_inside_begin_end(c)) c.state.accum.clear_value = value;
  });
}
void glClear(GLbitfield mask) {
  submit([=](Context& c) { clear(c, mask); });
}
void glDrawBuffer(GLenum mode) {
  submit([=](Context& c) { draw_buffer(c, mode); });
}
void glReadBuffer(GLenum mode) {
  submit([=](Context& c) { read_buffer(c, mode); });
}

}  // extern "C"
