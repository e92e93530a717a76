// Fog (spec 1.5 §3.10): glFog* and the fog coordinate glFogCoord* (GL 1.4),
// with its array glFogCoordPointer (§2.8: GL_FLOAT or GL_DOUBLE, client
// state, gl/vertex_array_state.cpp) and its EXT_fog_coord name.
// Errors as Mesa gives them: a bad name or mode GL_INVALID_ENUM, a negative
// density GL_INVALID_VALUE; the colour is clamped to [0, 1] when set. The
// fog itself is pipeline/fragment_ops.hpp fog_span.
#include <array>

#include "gl/component_conversion.hpp"
#include "gl/dispatch.hpp"
#include "gl/vertex_array_state.hpp"

namespace candela::gl {
namespace {

float clamp_unit(float v) {
  return v >= 1.0f ? 1.0f : (v > 0.0f ? v : 0.0f);  // NaN → 0
}

// `values` holds 4 for GL_FOG_COLOR, 1 otherwise.
void fog(Context& c, GLenum pname, const float* values) {
  if (reject_inside_begin_end(c)) return;
  FogState& f = c.state.fog;
  const float value = values[0];
  switch (pname) {
    case GL_FOG_MODE: {
      const auto mode = static_cast<GLenum>(value);
      if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2)
        return record_error(c, GL_INVALID_ENUM);
      f.mode = mode;
      return;
    }
    case GL_FOG_DENSITY:
      if (value < 0.0f) return record_error(c, GL_INVALID_VALUE);
      f.density = value;
      return;
    case GL_FOG_START:
      f.start = value;
      return;
    case GL_FOG_END:
      f.end = value;
      return;
    case GL_FOG_INDEX:
      f.index = value;
      return;
    case GL_FOG_COLOR:
      f.color = {clamp_unit(values[0]), clamp_unit(values[1]), clamp_unit(values[2]),
                 clamp_unit(values[3])};
      return;
    case GL_FOG_COORD_SRC: {
      const auto source = static_cast<GLenum>(value);
      if (source != GL_FOG_COORD && source != GL_FRAGMENT_DEPTH)
        return record_error(c, GL_INVALID_ENUM);
      f.coordinate_source = source;
      return;
    }
    default:
      record_error(c, GL_INVALID_ENUM);
  }
}

// The scalar forms: one value, the rest 0 — for GL_FOG_COLOR too, which
// the spec sets only through the vector forms; Mesa then takes (v, 0, 0, 0)
// without an error, and so do we.
void fog_scalar(Context& c, GLenum pname, float value) {
  const float values[4] = {value, 0, 0, 0};
  fog(c, pname, values);
}

// The values are read at the call, so a display list holds copies.
void submit_fog_vector(GLenum pname, std::array<float, 4> values) {
  submit([=](Context& c) { fog(c, pname, values.data()); });
}

// How many values glFog*v reads for `pname` (1, or 4 for the colour).
int fog_value_count(GLenum pname) {
  return pname == GL_FOG_COLOR ? 4 : 1;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glFogf(GLenum pname, GLfloat param) {
  submit([=](Context& c) { fog_scalar(c, pname, param); });
}
void glFogi(GLenum pname, GLint param) {
  submit([=](Context& c) { fog_scalar(c, pname, static_cast<float>(param)); });
}
void glFogfv(GLenum pname, const GLfloat* params) {
  if (!params) return;
  std::array<float, 4> values{params[0], 0, 0, 0};
  for (int i = 1; i < fog_value_count(pname); ++i) values[static_cast<size_t>(i)] = params[i];
  submit_fog_vector(pname, values);
}
void glFogiv(GLenum pname, const GLint* params) {
  if (!params) return;
  std::array<float, 4> values{static_cast<float>(params[0]), 0, 0, 0};
  if (pname == GL_FOG_COLOR)  // integer colours are normalised (table 2.9)
    for (size_t i = 0; i < 4; ++i) values[i] = normalized_to_float(params[i]);
  submit_fog_vector(pname, values);
}

void glFogCoordf(GLfloat coord) {
  submit([=](Context& c) { c.state.current.fog_coord = coord; });
}
void glFogCoordfv(const GLfloat* coord) {
  if (coord) glFogCoordf(coord[0]);
}
void glFogCoordd(GLdouble coord) {
  glFogCoordf(static_cast<GLfloat>(coord));
}
void glFogCoorddv(const GLdouble* coord) {
  if (coord) glFogCoordf(static_cast<GLfloat>(coord[0]));
}

void glFogCoordPointer(GLenum type, GLsizei stride, const void* pointer) {
  with_context(
      [=](Context& c) { set_array_pointer(c, ArrayKind::kFogCoord, 1, type, stride, pointer); });
}
void glFogCoordPointerEXT(GLenum type, GLsizei stride, const void* pointer) {
  glFogCoordPointer(type, stride, pointer);
}

}  // extern "C"
