// glAccum (spec 1.5 §4.2.4) over the context's accumulation buffer
// (pipeline/accum_buffer.hpp). The operations read and write the colour
// buffer directly, after the pipeline has finished what was queued, so they
// land in command order. Every operation is restricted to the scissor box
// when GL_SCISSOR_TEST is on (as Mesa: its glAccum works on the draw
// buffer's scissored bounds), GL_RETURN writes through the colour mask.
#include "gl/api_accum.hpp"

#include <algorithm>

#include "gl/dispatch.hpp"
#include "gl/render_mode.hpp"
#include "pipeline/accum_buffer.hpp"

namespace candela::gl {
namespace {

// The scissor box within the framebuffer, or the framebuffer.
raster::PixelRect accum_rect(const Context& c) {
  const raster::PixelRect bounds = c.framebuffer.bounds();
  const ScissorState& s = c.state.scissor;
  if (!s.test) return bounds;
  auto clamp = [](int64_t v, int32_t lo, int32_t hi) {
    return static_cast<int32_t>(std::clamp<int64_t>(v, lo, hi));
  };
  return {clamp(s.x, bounds.x_begin, bounds.x_end), clamp(s.y, bounds.y_begin, bounds.y_end),
          clamp(int64_t{s.x} + s.width, bounds.x_begin, bounds.x_end),
          clamp(int64_t{s.y} + s.height, bounds.y_begin, bounds.y_end)};
}

bool to_accum_op(GLenum op, pipeline::AccumOp& out) {
  switch (op) {
    case GL_ACCUM:
      out = pipeline::AccumOp::kAccum;
      return true;
    case GL_LOAD:
      out = pipeline::AccumOp::kLoad;
      return true;
    case GL_RETURN:
      out = pipeline::AccumOp::kReturn;
      return true;
    case GL_MULT:
      out = pipeline::AccumOp::kMult;
      return true;
    case GL_ADD:
      out = pipeline::AccumOp::kAdd;
      return true;
    default:
      return false;
  }
}

// Mesa's order of checks: the operation first (GL_INVALID_ENUM), then the
// buffer (GL_INVALID_OPERATION without one).
void accum(Context& c, GLenum op, float value) {
  if (reject_inside_begin_end(c)) return;
  pipeline::AccumOp accum_op{};
  if (!to_accum_op(op, accum_op)) return record_error(c, GL_INVALID_ENUM);
  if (c.config.accum_bits == 0) return record_error(c, GL_INVALID_OPERATION);
  if (c.render_mode.mode != GL_RENDER) return;  // nothing is drawn (§5.2, §5.3), as Mesa
  const raster::PixelRect rect = accum_rect(c);
  if (rect.empty()) return;
  // GL_RETURN to GL_NONE writes no colour (spec §4.2.1): a mask of nothing.
  std::array<bool, 4> mask = c.state.color_buffer.mask;
  if (c.state.color_buffer.draw_buffer == GL_NONE) mask = {false, false, false, false};
  if (accum_op == pipeline::AccumOp::kReturn && mask == std::array<bool, 4>{}) return;
  c.pipeline.finish();
  pipeline::resize_accum_buffer(c.accum_buffer, c.framebuffer.width(), c.framebuffer.height());
  pipeline::apply_accum(c.accum_buffer, accum_op, value, rect, c.framebuffer.color, mask);
  // GL_RETURN writes every sample of a multisampled framebuffer.
  if (accum_op == pipeline::AccumOp::kReturn)
    pipeline::broadcast_color_to_samples(c.sample_buffers, c.framebuffer.color, rect);
}

}  // namespace

void clear_accum(Context& c) {
  if (c.config.accum_bits == 0) return;
  const raster::PixelRect rect = accum_rect(c);
  pipeline::resize_accum_buffer(c.accum_buffer, c.framebuffer.width(), c.framebuffer.height());
  if (!rect.empty()) pipeline::clear_accum_buffer(c.accum_buffer, c.state.accum.clear_value, rect);
}

}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glAccum(GLenum op, GLfloat value) {
  submit([=](Context& c) { accum(c, op, value); });
}

}  // extern "C"
