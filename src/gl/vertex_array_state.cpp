#include "gl/vertex_array_state.hpp"

#include <array>
#include <cstddef>

#include "gl/dispatch.hpp"

namespace candela::gl {
namespace {

bool valid_size(ArrayKind kind, GLint size) {
  switch (kind) {
    case ArrayKind::kVertex:
      return size >= 2 && size <= 4;
    case ArrayKind::kColor:
      return size == 3 || size == 4;
    case ArrayKind::kTexcoord:
      return size >= 1 && size <= 4;
    case ArrayKind::kSecondaryColor:
      // GL 1.4 §2.8 table 2.4: 3 only. Mesa also takes 4 (GL 3's BGRA
      // rule); Candela follows the 1.4 spec.
      return size == 3;
    default:  // normals have 3 components, edge flags 1: no size argument
      return true;
  }
}

bool valid_type(ArrayKind kind, GLenum type) {
  switch (kind) {
    case ArrayKind::kVertex:
    case ArrayKind::kTexcoord:
      return type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
    case ArrayKind::kNormal:
      return type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
             type == GL_DOUBLE;
    case ArrayKind::kColor:
    case ArrayKind::kSecondaryColor:
      return component_size(type) != 0;
    case ArrayKind::kFogCoord:
      return type == GL_FLOAT || type == GL_DOUBLE;
    case ArrayKind::kIndex:
      return type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT ||
             type == GL_DOUBLE;
    default:
      return type == GL_UNSIGNED_BYTE;  // GLboolean
  }
}

ArrayPointer& array_of(VertexArrayState& arrays, ArrayKind kind) {
  switch (kind) {
    case ArrayKind::kVertex:
      return arrays.vertex;
    case ArrayKind::kNormal:
      return arrays.normal;
    case ArrayKind::kColor:
      return arrays.color;
    case ArrayKind::kTexcoord:
      return arrays.texcoord[arrays.client_active_texture - GL_TEXTURE0];
    case ArrayKind::kSecondaryColor:
      return arrays.secondary_color;
    case ArrayKind::kFogCoord:
      return arrays.fog_coord;
    case ArrayKind::kIndex:
      return arrays.index;
    default:
      return arrays.edge_flag;
  }
}

// One row of table 2.5: which arrays a format enables, their sizes, the
// colour type, the offsets (in bytes) and the stride of a tightly packed element.
struct InterleavedFormat {
  GLenum format;
  GLint texcoord_size, color_size, vertex_size;  // 0: array disabled
  bool normal;
  GLenum color_type;
  int color_offset, normal_offset, vertex_offset, packed_stride;
};

constexpr int kF = sizeof(GLfloat);
constexpr int kC = 4 * sizeof(GLubyte);  // rounded up to a multiple of kF (it is one)

constexpr std::array<InterleavedFormat, 14> kInterleavedFormats{{
    {GL_V2F, 0, 0, 2, false, 0, 0, 0, 0, 2 * kF},
    {GL_V3F, 0, 0, 3, false, 0, 0, 0, 0, 3 * kF},
    {GL_C4UB_V2F, 0, 4, 2, false, GL_UNSIGNED_BYTE, 0, 0, kC, kC + 2 * kF},
    {GL_C4UB_V3F, 0, 4, 3, false, GL_UNSIGNED_BYTE, 0, 0, kC, kC + 3 * kF},
    {GL_C3F_V3F, 0, 3, 3, false, GL_FLOAT, 0, 0, 3 * kF, 6 * kF},
    {GL_N3F_V3F, 0, 0, 3, true, 0, 0, 0, 3 * kF, 6 * kF},
    {GL_C4F_N3F_V3F, 0, 4, 3, true, GL_FLOAT, 0, 4 * kF, 7 * kF, 10 * kF},
    {GL_T2F_V3F, 2, 0, 3, false, 0, 0, 0, 2 * kF, 5 * kF},
    {GL_T4F_V4F, 4, 0, 4, false, 0, 0, 0, 4 * kF, 8 * kF},
    {GL_T2F_C4UB_V3F, 2, 4, 3, false, GL_UNSIGNED_BYTE, 2 * kF, 0, kC + 2 * kF, kC + 5 * kF},
    {GL_T2F_C3F_V3F, 2, 3, 3, false, GL_FLOAT, 2 * kF, 0, 5 * kF, 8 * kF},
    {GL_T2F_N3F_V3F, 2, 0, 3, true, 0, 0, 2 * kF, 5 * kF, 8 * kF},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, true, GL_FLOAT, 2 * kF, 6 * kF, 9 * kF, 12 * kF},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 4, true, GL_FLOAT, 4 * kF, 8 * kF, 11 * kF, 15 * kF},
}};

const InterleavedFormat* find_interleaved_format(GLenum format) {
  for (const InterleavedFormat& entry : kInterleavedFormats)
    if (entry.format == format) return &entry;
  return nullptr;
}

}  // namespace

int component_size(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    case GL_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

void set_array_pointer(Context& context, ArrayKind kind, GLint size, GLenum type, GLsizei stride,
                       const void* pointer) {
  if (reject_inside_begin_end(context)) return;
  if (stride < 0) return record_error(context, GL_INVALID_VALUE);
  if (!valid_type(kind, type)) return record_error(context, GL_INVALID_ENUM);
  if (!valid_size(kind, size)) return record_error(context, GL_INVALID_VALUE);
  ArrayPointer& array = array_of(context.client.arrays, kind);
  array.size = size;
  array.type = type;
  array.stride = stride;
  array.pointer = pointer;
}

void set_client_state(Context& context, GLenum array, bool enabled) {
  if (reject_inside_begin_end(context)) return;
  VertexArrayState& arrays = context.client.arrays;
  switch (array) {
    case GL_VERTEX_ARRAY:
      arrays.vertex.enabled = enabled;
      return;
    case GL_NORMAL_ARRAY:
      arrays.normal.enabled = enabled;
      return;
    case GL_COLOR_ARRAY:
      arrays.color.enabled = enabled;
      return;
    case GL_TEXTURE_COORD_ARRAY:
      array_of(arrays, ArrayKind::kTexcoord).enabled = enabled;
      return;
    case GL_EDGE_FLAG_ARRAY:
      arrays.edge_flag.enabled = enabled;
      return;
    case GL_SECONDARY_COLOR_ARRAY:
      arrays.secondary_color.enabled = enabled;
      return;
    case GL_INDEX_ARRAY:
      arrays.index.enabled = enabled;  // nothing reads it in an RGBA context
      return;
    case GL_FOG_COORD_ARRAY:
      arrays.fog_coord.enabled = enabled;
      return;
    default:
      return record_error(context, GL_INVALID_ENUM);
  }
}

void set_client_active_texture(Context& context, GLenum texture) {
  if (reject_inside_begin_end(context)) return;
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + pipeline::kMaxTextureUnits)
    return record_error(context, GL_INVALID_ENUM);
  context.client.arrays.client_active_texture = texture;
}

void set_interleaved_arrays(Context& context, GLenum format, GLsizei stride, const void* pointer) {
  if (reject_inside_begin_end(context)) return;
  if (stride < 0) return record_error(context, GL_INVALID_VALUE);
  const InterleavedFormat* layout = find_interleaved_format(format);
  if (!layout) return record_error(context, GL_INVALID_ENUM);
  const GLsizei element_stride = stride != 0 ? stride : layout->packed_stride;
  const auto* base = static_cast<const std::byte*>(pointer);
  VertexArrayState& arrays = context.client.arrays;
  // §2.8: the edge flag and index arrays are disabled; the secondary colour
  // and fog coordinate arrays stay as they are, as in Mesa (probed).
  arrays.edge_flag.enabled = false;
  arrays.index.enabled = false;
  ArrayPointer& texcoord = array_of(arrays, ArrayKind::kTexcoord);
  texcoord.enabled = layout->texcoord_size != 0;
  if (texcoord.enabled) texcoord = {true, layout->texcoord_size, GL_FLOAT, element_stride, base};
  arrays.color.enabled = layout->color_size != 0;
  if (arrays.color.enabled)
    arrays.color = {true, layout->color_size, layout->color_type, element_stride,
                    base + layout->color_offset};
  arrays.normal.enabled = layout->normal;
  if (layout->normal)
    arrays.normal = {true, 3, GL_FLOAT, element_stride, base + layout->normal_offset};
  arrays.vertex = {true, layout->vertex_size, GL_FLOAT, element_stride,
                   base + layout->vertex_offset};
}

void push_client_attrib(Context& context, GLbitfield mask) {
  if (reject_inside_begin_end(context)) return;
  if (static_cast<int>(context.client_attrib_stack.size()) >= kMaxClientAttribStackDepth)
    return record_error(context, GL_STACK_OVERFLOW);
  context.client_attrib_stack.push_back({mask, context.client});
}

void pop_client_attrib(Context& context) {
  if (reject_inside_begin_end(context)) return;
  if (context.client_attrib_stack.empty()) return record_error(context, GL_STACK_UNDERFLOW);
  const ClientAttribStackEntry& entry = context.client_attrib_stack.back();
  if (entry.mask & GL_CLIENT_VERTEX_ARRAY_BIT) context.client.arrays = entry.saved.arrays;
  if (entry.mask & GL_CLIENT_PIXEL_STORE_BIT) context.client.pixel_store = entry.saved.pixel_store;
  context.client_attrib_stack.pop_back();
}

}  // namespace candela::gl
