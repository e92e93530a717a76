#include "gl/vertex_array_fetch.hpp"

#include <cstddef>
#include <cstring>

#include "gl/begin_end.hpp"
#include "gl/component_conversion.hpp"
#include "gl/vertex_array_state.hpp"

namespace candela::gl {
namespace {

using ComponentReader = void (*)(const std::byte* element, int size, float* out);

template <class T, bool kNormalized>
void read_components(const std::byte* element, int size, float* out) {
  for (int i = 0; i < size; ++i) {
    T value;
    std::memcpy(&value, element + i * sizeof(T), sizeof(T));
    if constexpr (kNormalized) {
      out[i] = normalized_to_float(value);
    } else {
      out[i] = component_to_float(value);
    }
  }
}

template <bool kNormalized>
ComponentReader reader_for(GLenum type) {
  switch (type) {
    case GL_BYTE:
      return read_components<GLbyte, kNormalized>;
    case GL_UNSIGNED_BYTE:
      return read_components<GLubyte, kNormalized>;
    case GL_SHORT:
      return read_components<GLshort, kNormalized>;
    case GL_UNSIGNED_SHORT:
      return read_components<GLushort, kNormalized>;
    case GL_INT:
      return read_components<GLint, kNormalized>;
    case GL_UNSIGNED_INT:
      return read_components<GLuint, kNormalized>;
    case GL_DOUBLE:
      return read_components<GLdouble, kNormalized>;
    default:
      return read_components<GLfloat, kNormalized>;
  }
}

// One enabled array, resolved once per draw: where element i starts and how
// to read its components.
struct BoundArray {
  const std::byte* base = nullptr;
  size_t stride = 0;
  int size = 0;
  ComponentReader read = nullptr;

  // Reads element `index` over `defaults` (missing components keep them).
  Vec4 fetch(size_t index, Vec4 defaults) const {
    float values[4] = {defaults.x, defaults.y, defaults.z, defaults.w};
    read(base + index * stride, size, values);
    return {values[0], values[1], values[2], values[3]};
  }
};

struct BoundArrays {
  uint32_t mask = 0;
  BoundArray vertex, color, normal, edge_flag, secondary_color, fog_coord;
  std::array<BoundArray, pipeline::kMaxTextureUnits> texcoords;
};

bool bind(const ArrayPointer& array, bool normalized, BoundArray& bound) {
  if (!array.enabled || array.pointer == nullptr) return false;
  bound.base = static_cast<const std::byte*>(array.pointer);
  bound.size = array.size;
  bound.stride = array.stride != 0 ? static_cast<size_t>(array.stride)
                                   : static_cast<size_t>(array.size * component_size(array.type));
  bound.read = normalized ? reader_for<true>(array.type) : reader_for<false>(array.type);
  return true;
}

BoundArrays bind_arrays(const VertexArrayState& arrays) {
  BoundArrays bound;
  if (bind(arrays.vertex, false, bound.vertex)) bound.mask |= kFromVertexArray;
  if (bind(arrays.color, true, bound.color)) bound.mask |= kFromColorArray;
  if (bind(arrays.normal, true, bound.normal)) bound.mask |= kFromNormalArray;
  if (bind(arrays.edge_flag, false, bound.edge_flag)) bound.mask |= kFromEdgeFlagArray;
  if (bind(arrays.secondary_color, true, bound.secondary_color))
    bound.mask |= kFromSecondaryColorArray;
  if (bind(arrays.fog_coord, false, bound.fog_coord)) bound.mask |= kFromFogCoordArray;
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    if (bind(arrays.texcoord[unit], false, bound.texcoords[unit]))
      bound.mask |= kFromTexcoordArray0 << unit;
  return bound;
}

void read_element(const BoundArrays& bound, size_t index, pipeline::VertexInput& vertex) {
  const uint32_t mask = bound.mask;
  if (mask & kFromVertexArray) vertex.position = bound.vertex.fetch(index, {0, 0, 0, 1});
  if (mask & kFromColorArray) vertex.color = bound.color.fetch(index, {0, 0, 0, 1});
  if (mask & kFromNormalArray) vertex.normal = bound.normal.fetch(index, {}).xyz();
  if (mask & kFromEdgeFlagArray)
    vertex.edge_flag = bound.edge_flag.base[index * bound.edge_flag.stride] != std::byte{0};
  if (mask & kFromSecondaryColorArray)
    vertex.secondary_color = bound.secondary_color.fetch(index, {0, 0, 0, 1}).xyz();
  if (mask & kFromFogCoordArray) vertex.fog_coord = bound.fog_coord.fetch(index, {}).x;
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    if (mask & (kFromTexcoordArray0 << unit))
      vertex.texcoords[unit] = bound.texcoords[unit].fetch(index, {0, 0, 0, 1});
}

pipeline::VertexInput current_vertex(const CurrentState& current) {
  return {{0, 0, 0, 1},      current.color,
          current.normal,    current.texcoords,
          current.edge_flag, 0,
          current.fog_coord, current.secondary_color.xyz()};
}

template <class IndexAt>
void gather(const Context& context, size_t count, IndexAt index_at, GatheredVertices& gathered) {
  const BoundArrays bound = bind_arrays(context.client.arrays);
  gathered.from_arrays = bound.mask;
  gathered.vertices.clear();
  if (!(bound.mask & kFromVertexArray)) return;  // no vertex array: nothing to draw
  gathered.vertices.resize(count, current_vertex(context.state.current));
  for (size_t i = 0; i < count; ++i) read_element(bound, index_at(i), gathered.vertices[i]);
}

template <class T>
size_t load_index(const void* indices, size_t i) {
  T value;
  std::memcpy(&value, static_cast<const std::byte*>(indices) + i * sizeof(T), sizeof(T));
  return value;
}

}  // namespace

void gather_vertex_range(const Context& context, GLint first, GLsizei count,
                         GatheredVertices& out) {
  const auto start = static_cast<size_t>(first);
  gather(
      context, static_cast<size_t>(count), [start](size_t i) { return start + i; }, out);
}

void gather_indexed_vertices(const Context& context, GLsizei count, GLenum type,
                             const void* indices, GatheredVertices& out) {
  const auto n = static_cast<size_t>(count);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return gather(
          context, n, [indices](size_t i) { return load_index<GLubyte>(indices, i); }, out);
    case GL_UNSIGNED_SHORT:
      return gather(
          context, n, [indices](size_t i) { return load_index<GLushort>(indices, i); }, out);
    default:
      return gather(
          context, n, [indices](size_t i) { return load_index<GLuint>(indices, i); }, out);
  }
}

ArrayElement fetch_array_element(const Context& context, GLint index) {
  const BoundArrays bound = bind_arrays(context.client.arrays);
  ArrayElement element{bound.mask, current_vertex(context.state.current)};
  read_element(bound, static_cast<size_t>(index), element.vertex);
  return element;
}

void apply_array_element(Context& context, const ArrayElement& element) {
  CurrentState& current = context.state.current;
  const uint32_t mask = element.from_arrays;
  const pipeline::VertexInput& vertex = element.vertex;
  if (mask & kFromColorArray) current.color = vertex.color;
  if (mask & kFromNormalArray) current.normal = vertex.normal;
  if (mask & kFromEdgeFlagArray) current.edge_flag = vertex.edge_flag;
  if (mask & kFromSecondaryColorArray) current.secondary_color = Vec4(vertex.secondary_color, 1);
  if (mask & kFromFogCoordArray) current.fog_coord = vertex.fog_coord;
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    if (mask & (kFromTexcoordArray0 << unit)) current.texcoords[unit] = vertex.texcoords[unit];
  if (mask & kFromVertexArray) emit_vertex(context, vertex.position);
}

void refresh_current_attributes(const CurrentState& current, GatheredVertices& gathered) {
  if (gathered.vertices.empty()) return;
  const uint32_t mask = gathered.from_arrays;
  // Every vertex holds the same values where no array was read: when the
  // first one is up to date, all are (always so outside display lists).
  const pipeline::VertexInput& first = gathered.vertices.front();
  bool up_to_date =
      ((mask & kFromColorArray) || first.color == current.color) &&
      ((mask & kFromNormalArray) || first.normal == current.normal) &&
      ((mask & kFromEdgeFlagArray) || first.edge_flag == current.edge_flag) &&
      ((mask & kFromFogCoordArray) || first.fog_coord == current.fog_coord) &&
      ((mask & kFromSecondaryColorArray) || first.secondary_color == current.secondary_color.xyz());
  for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
    up_to_date = up_to_date && ((mask & (kFromTexcoordArray0 << unit)) ||
                                first.texcoords[unit] == current.texcoords[unit]);
  if (up_to_date) return;
  for (pipeline::VertexInput& vertex : gathered.vertices) {
    if (!(mask & kFromColorArray)) vertex.color = current.color;
    if (!(mask & kFromNormalArray)) vertex.normal = current.normal;
    if (!(mask & kFromEdgeFlagArray)) vertex.edge_flag = current.edge_flag;
    if (!(mask & kFromFogCoordArray)) vertex.fog_coord = current.fog_coord;
    if (!(mask & kFromSecondaryColorArray)) vertex.secondary_color = current.secondary_color.xyz();
    for (int unit = 0; unit < pipeline::kMaxTextureUnits; ++unit)
      if (!(mask & (kFromTexcoordArray0 << unit))) vertex.texcoords[unit] = current.texcoords[unit];
  }
}

}  // namespace candela::gl
