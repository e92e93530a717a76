// Reading vertices out of the client arrays (spec 2.1 §2.8): glArrayElement,
// glDrawArrays, glDrawElements and glDrawRangeElements all come here.
//
// Consumes: the client array state (gl/client_state.hpp) and the current
// attributes, which stand in for the disabled arrays. Produces: vertices
// (pipeline::VertexInput) with a mask of the attributes read from arrays.
// The arrays are read when the command is issued — also when it is compiled
// into a display list (§5.4) — while the attributes of disabled arrays are
// the current ones when the vertices are drawn: a recorded draw refreshes
// them at playback (refresh_current_attributes), as if the list held the
// glVertex/glColor/... calls glArrayElement stands for.
// An enabled array with a null pointer is treated as disabled (there are no
// buffer objects to make it an offset), so it cannot crash.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/context.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl {

// Attributes taken from arrays: bit set means "read from the array".
inline constexpr uint32_t kFromVertexArray = 1u << 0;
inline constexpr uint32_t kFromColorArray = 1u << 1;
inline constexpr uint32_t kFromNormalArray = 1u << 2;
inline constexpr uint32_t kFromEdgeFlagArray = 1u << 3;
inline constexpr uint32_t kFromTexcoordArray0 = 1u << 4;  // << unit
inline constexpr uint32_t kFromSecondaryColorArray = 1u << 8;
inline constexpr uint32_t kFromFogCoordArray = 1u << 9;

// Elements first … first + count - 1 (glDrawArrays); first, count >= 0.
// The vertices go into `out`, whose capacity is reused (a draw executed at
// once gathers into the context's scratch buffer and allocates nothing once
// it has grown to the draw's size).
void gather_vertex_range(const Context& context, GLint first, GLsizei count, GatheredVertices& out);
// The elements `indices` names, of GL_UNSIGNED_BYTE/SHORT/INT `type` (glDrawElements).
void gather_indexed_vertices(const Context& context, GLsizei count, GLenum type,
                             const void* indices, GatheredVertices& out);

// One element (glArrayElement), attributes of disabled arrays left at
// their current values; `from_arrays` tells which were read.
struct ArrayElement {
  uint32_t from_arrays = 0;
  pipeline::VertexInput vertex;
};
ArrayElement fetch_array_element(const Context& context, GLint index);

// glArrayElement's effect: the attributes read from arrays become current,
// then (with the vertex array enabled) a vertex is emitted.
void apply_array_element(Context& context, const ArrayElement& element);

// Overwrites the attributes not read from arrays with the current ones.
void refresh_current_attributes(const CurrentState& current, GatheredVertices& gathered);

}  // namespace candela::gl
