// glPixelTransfer, glPixelMap and glGetPixelMap (spec 1.5 §3.6.3, §6.1.3):
// the state of gl/pixel_transfer_state.hpp. The ARB_imaging parameters
// (colour table, convolution, colour matrix) are GL_INVALID_ENUM: the
// imaging subset is not advertised. glPixelTransfer and glPixelMap are
// compiled into display lists (§5.4), glPixelMap with its values copied at
// compile time and checked when it runs, as Mesa does; the queries are not.
//
// Conversions, as Mesa's (OSMesa probe, tests/conformance/programs/
// pixel_maps_state.c): glPixelTransfer's integer parameters truncate
// toward zero; colour maps store [0, 1] (unsigned integers c / (2^n − 1),
// floats clamped), index maps the values as floats (S_TO_S rounded to
// integers); glGetPixelMapuiv returns colour entries as v · (2^32 − 1)
// truncated, glGetPixelMapusv as v · 65535 rounded to nearest even, and
// index entries as integers. Mesa departs from the spec for index maps
// in two places, where Candela follows the spec: it accepts a
// non-power-of-two GL_PIXEL_MAP_I_TO_I (§3.6.3 asks powers of two of all
// I_TO_* maps), and glGetPixelMapuiv converts I_TO_I entries as colours and
// returns the float bits of S_TO_S entries (§6.1.3: index maps hold
// integers).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

std::optional<PixelMapIndex> map_index(GLenum map) {
  if (map < GL_PIXEL_MAP_I_TO_I || map > GL_PIXEL_MAP_A_TO_A) return std::nullopt;
  return static_cast<PixelMapIndex>(map - GL_PIXEL_MAP_I_TO_I);
}

bool is_index_map(PixelMapIndex which) {
  return which == PixelMapIndex::kIToI || which == PixelMapIndex::kSToS;
}

// A float parameter as an integer one: truncated toward zero, saturated.
int truncate_parameter(float value) {
  if (std::isnan(value)) return 0;
  return static_cast<int>(std::clamp(static_cast<double>(value), -2147483648.0, 2147483647.0));
}

void pixel_transfer(Context& c, GLenum pname, float value) {
  if (reject_inside_begin_end(c)) return;
  PixelTransferState& s = c.state.pixel.transfer;
  switch (pname) {
    case GL_MAP_COLOR:
      s.map_color = value != 0.0f;
      return;
    case GL_MAP_STENCIL:
      s.map_stencil = value != 0.0f;
      return;
    case GL_INDEX_SHIFT:
      s.index_shift = truncate_parameter(value);
      return;
    case GL_INDEX_OFFSET:
      s.index_offset = truncate_parameter(value);
      return;
    case GL_RED_SCALE:
      s.scale[0] = value;
      return;
    case GL_GREEN_SCALE:
      s.scale[1] = value;
      return;
    case GL_BLUE_SCALE:
      s.scale[2] = value;
      return;
    case GL_ALPHA_SCALE:
      s.scale[3] = value;
      return;
    case GL_RED_BIAS:
      s.bias[0] = value;
      return;
    case GL_GREEN_BIAS:
      s.bias[1] = value;
      return;
    case GL_BLUE_BIAS:
      s.bias[2] = value;
      return;
    case GL_ALPHA_BIAS:
      s.bias[3] = value;
      return;
    case GL_DEPTH_SCALE:
      s.depth_scale = value;
      return;
    case GL_DEPTH_BIAS:
      s.depth_bias = value;
      return;
    default:
      return record_error(c, GL_INVALID_ENUM);
  }
}

// The values of one glPixelMap call, converted to the stored floats when
// the call is issued (a display list keeps them).
struct PixelMapCommand {
  GLenum map = 0;
  GLsizei size = 0;
  std::vector<float> values;  // empty when the size is out of range or no values were given
};

// Mesa's order of the checks: the size, the power of two of an index
// map, then the map enum.
void pixel_map(Context& c, const PixelMapCommand& command) {
  if (reject_inside_begin_end(c)) return;
  if (command.size < 1 || command.size > kMaxPixelMapTable)
    return record_error(c, GL_INVALID_VALUE);
  const std::optional<PixelMapIndex> which = map_index(command.map);
  const bool power_of_two = (command.size & (command.size - 1)) == 0;
  if (which && *which <= PixelMapIndex::kIToA && !power_of_two)
    return record_error(c, GL_INVALID_VALUE);
  if (!which) return record_error(c, GL_INVALID_ENUM);
  if (command.values.empty()) return;  // a NULL pointer: nothing to store
  PixelMap& map = c.state.pixel.transfer.maps[static_cast<size_t>(*which)];
  map.size = command.size;
  std::copy(command.values.begin(), command.values.end(), map.values.begin());
}

// `convert(value, index_map)` gives the stored float of one client value.
template <class T, class Convert>
void submit_pixel_map(GLenum map, GLsizei size, const T* values, Convert convert) {
  auto command = std::make_shared<PixelMapCommand>();
  command->map = map;
  command->size = size;
  const std::optional<PixelMapIndex> which = map_index(map);
  if (which && values && size >= 1 && size <= kMaxPixelMapTable) {
    command->values.resize(static_cast<size_t>(size));
    const bool index_map = is_index_map(*which);
    for (size_t i = 0; i < command->values.size(); ++i) {
      float v = convert(values[i], index_map);
      if (*which == PixelMapIndex::kSToS) v = std::round(v);
      if (!index_map) v = v > 0.0f ? std::min(v, 1.0f) : 0.0f;  // NaN → 0
      command->values[i] = v;
    }
  }
  submit([=](Context& c) { pixel_map(c, *command); });
}

// `convert(value, index_map)` gives the client value of one stored float.
template <class T, class Convert>
void get_pixel_map(GLenum map, T* values, Convert convert) {
  with_context([&](Context& c) {
    if (reject_inside_begin_end(c)) return;
    const std::optional<PixelMapIndex> which = map_index(map);
    if (!which) return record_error(c, GL_INVALID_ENUM);
    if (!values) return;
    const PixelMap& m = c.state.pixel.transfer.map(*which);
    for (int i = 0; i < m.size; ++i)
      values[i] = convert(m.values[static_cast<size_t>(i)], is_index_map(*which));
  });
}

// A stored index entry as an integer: truncated toward zero, modulo 2^32.
GLuint index_entry(float v) {
  if (!(std::fabs(v) < 9.2e18f)) return 0;
  return static_cast<GLuint>(static_cast<int64_t>(v));
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glPixelTransferf(GLenum pname, GLfloat param) {
  submit([=](Context& c) { pixel_transfer(c, pname, param); });
}

void glPixelTransferi(GLenum pname, GLint param) {
  submit([=](Context& c) { pixel_transfer(c, pname, static_cast<float>(param)); });
}

void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  submit_pixel_map(map, mapsize, values, [](GLfloat v, bool) { return v; });
}

void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  submit_pixel_map(map, mapsize, values, [](GLuint v, bool index_map) {
    return index_map ? static_cast<float>(v) : static_cast<float>(v / 4294967295.0);
  });
}

void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  submit_pixel_map(map, mapsize, values, [](GLushort v, bool index_map) {
    return index_map ? static_cast<float>(v) : static_cast<float>(v) / 65535.0f;
  });
}

void glGetPixelMapfv(GLenum map, GLfloat* values) {
  get_pixel_map(map, values, [](float v, bool) { return v; });
}

void glGetPixelMapuiv(GLenum map, GLuint* values) {
  get_pixel_map(map, values, [](float v, bool index_map) {
    return index_map ? index_entry(v) : static_cast<GLuint>(static_cast<double>(v) * 4294967295.0);
  });
}

void glGetPixelMapusv(GLenum map, GLushort* values) {
  get_pixel_map(map, values, [](float v, bool index_map) {
    if (index_map)
      return static_cast<GLushort>(std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 65535.0f));
    return static_cast<GLushort>(std::nearbyint(v * 65535.0f));
  });
}

}  // extern "C"
