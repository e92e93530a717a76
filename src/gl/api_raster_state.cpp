// Rasterization state (spec §3.3–3.5, §5.6): shade model, polygon mode,
// culling, point size, line width and stipple, polygon stipple and offset,
// hints.
#include <algorithm>
#include <array>

#include "gl/dispatch.hpp"
#include "gl/pixel_transfer.hpp"

namespace candela::gl {
namespace {

using StipplePattern = std::array<uint32_t, 32>;

void shade_model(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  // GL_PHONG_WIN: GL_WIN_phong_shading, per-fragment lighting (docs/extensions.md).
  if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN)
    return record_error(c, GL_INVALID_ENUM);
  c.state.lighting.shade_model = mode;
}

bool is_face(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

void polygon_mode(Context& c, GLenum face, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (!is_face(face) || (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL))
    return record_error(c, GL_INVALID_ENUM);
  if (face != GL_BACK) c.state.polygon.mode_front = mode;
  if (face != GL_FRONT) c.state.polygon.mode_back = mode;
}

void cull_face(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (!is_face(mode)) return record_error(c, GL_INVALID_ENUM);
  c.state.polygon.cull_face_mode = mode;
}

void front_face(Context& c, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (mode != GL_CW && mode != GL_CCW) return record_error(c, GL_INVALID_ENUM);
  c.state.polygon.front_face = mode;
}

// Sizes are stored as given and clamped when drawn (a NaN size draws as 1).
// The spec's error is for size <= 0 (§3.3, §3.4), which NaN is not: NaN is
// stored without an error, as Mesa does.
void point_size(Context& c, float size) {
  if (reject_inside_begin_end(c)) return;
  if (size <= 0.0f) return record_error(c, GL_INVALID_VALUE);
  c.state.point.size = size;
}

void line_width(Context& c, float width) {
  if (reject_inside_begin_end(c)) return;
  if (width <= 0.0f) return record_error(c, GL_INVALID_VALUE);
  c.state.line.width = width;
}

void line_stipple(Context& c, GLint factor, GLushort pattern) {
  if (reject_inside_begin_end(c)) return;
  c.state.line.stipple_factor = std::clamp(factor, 1, 256);  // spec §3.4.2
  c.state.line.stipple_pattern = pattern;
}

void polygon_offset(Context& c, float factor, float units) {
  if (reject_inside_begin_end(c)) return;
  c.state.polygon.offset.factor = factor;
  c.state.polygon.offset.units = units;
}

void hint(Context& c, GLenum target, GLenum mode) {
  if (reject_inside_begin_end(c)) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
    return record_error(c, GL_INVALID_ENUM);
  HintState& h = c.state.hints;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT:
      h.perspective_correction = mode;
      break;
    case GL_POINT_SMOOTH_HINT:
      h.point_smooth = mode;
      break;
    case GL_LINE_SMOOTH_HINT:
      h.line_smooth = mode;
      break;
    case GL_POLYGON_SMOOTH_HINT:
      h.polygon_smooth = mode;
      break;
    case GL_FOG_HINT:
      h.fog = mode;
      break;
    case GL_GENERATE_MIPMAP_HINT:
      h.generate_mipmap = mode;
      break;
    case GL_TEXTURE_COMPRESSION_HINT:
      h.texture_compression = mode;
      break;
    case GL_PHONG_HINT_WIN:  // accepted and queryable; every mode lights per fragment
      h.phong = mode;
      break;
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

// Row r of the pattern holds pixel x of the row in bit 31 - x.
StipplePattern unpack_stipple(const GLubyte* mask, const PixelStoreModes& modes) {
  StipplePattern pattern{};
  for (int row = 0; row < 32; ++row)
    for (int column = 0; column < 32; ++column) {
      BitAddress a = bitmap_address(modes, 32, row, column);
      if ((mask[a.byte] >> a.bit) & 1) pattern[static_cast<size_t>(row)] |= 1u << (31 - column);
    }
  return pattern;
}

void pack_stipple(const StipplePattern& pattern, GLubyte* mask, const PixelStoreModes& modes) {
  for (int row = 0; row < 32; ++row)
    for (int column = 0; column < 32; ++column) {
      BitAddress a = bitmap_address(modes, 32, row, column);
      bool on = (pattern[static_cast<size_t>(row)] >> (31 - column)) & 1u;
      auto bit = static_cast<GLubyte>(1u << a.bit);
      mask[a.byte] = static_cast<GLubyte>(on ? mask[a.byte] | bit : mask[a.byte] & ~bit);
    }
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glShadeModel(GLenum mode) {
  submit([=](Context& c) { shade_model(c, mode); });
}
void glPolygonMode(GLenum face, GLenum mode) {
  submit([=](Context& c) { polygon_mode(c, face, mode); });
}
void glCullFace(GLenum mode) {
  submit([=](Context& c) { cull_face(c, mode); });
}
void glFrontFace(GLenum mode) {
  submit([=](Context& c) { front_face(c, mode); });
}
void glPointSize(GLfloat size) {
  submit([=](Context& c) { point_size(c, size); });
}
void glLineWidth(GLfloat width) {
  submit([=](Context& c) { line_width(c, width); });
}
void glLineStipple(GLint factor, GLushort pattern) {
  submit([=](Context& c) { line_stipple(c, factor, pattern); });
}
void glPolygonOffset(GLfloat factor, GLfloat units) {
  submit([=](Context& c) { polygon_offset(c, factor, units); });
}
void glHint(GLenum target, GLenum mode) {
  submit([=](Context& c) { hint(c, target, mode); });
}

// The mask is unpacked when the command is issued (with the unpack modes
// of that moment), so a display list holds the pattern (spec §5.4).
void glPolygonStipple(const GLubyte* mask) {
  Context* context = entry_context();
  if (!context || !mask) return;
  StipplePattern pattern = unpack_stipple(mask, context->client.pixel_store.unpack);
  submit([=](Context& c) {
    if (reject_inside_begin_end(c)) return;
    c.state.polygon_stipple_pattern = pattern;
  });
}

void glGetPolygonStipple(GLubyte* mask) {
  with_context([=](Context& c) {
    if (reject_inside_begin_end(c) || !mask) return;
    pack_stipple(c.state.polygon_stipple_pattern, mask, c.client.pixel_store.pack);
  });
}

}  // extern "C"
