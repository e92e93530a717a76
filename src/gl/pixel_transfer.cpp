#include "gl/pixel_transfer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace candela::gl {
namespace {

// A packed type (table 3.8): total bytes and field widths, most
// significant field first as the name lists them.
struct PackedType {
  GLenum type;
  int bytes;
  std::array<int, 4> widths;
  int fields;
  bool reversed;
};

constexpr std::array kPackedTypes{
    PackedType{GL_UNSIGNED_BYTE_3_3_2, 1, {3, 3, 2, 0}, 3, false},
    PackedType{GL_UNSIGNED_BYTE_2_3_3_REV, 1, {2, 3, 3, 0}, 3, true},
    PackedType{GL_UNSIGNED_SHORT_5_6_5, 2, {5, 6, 5, 0}, 3, false},
    PackedType{GL_UNSIGNED_SHORT_5_6_5_REV, 2, {5, 6, 5, 0}, 3, true},
    PackedType{GL_UNSIGNED_SHORT_4_4_4_4, 2, {4, 4, 4, 4}, 4, false},
    PackedType{GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, {4, 4, 4, 4}, 4, true},
    PackedType{GL_UNSIGNED_SHORT_5_5_5_1, 2, {5, 5, 5, 1}, 4, false},
    PackedType{GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, {1, 5, 5, 5}, 4, true},
    PackedType{GL_UNSIGNED_INT_8_8_8_8, 4, {8, 8, 8, 8}, 4, false},
    PackedType{GL_UNSIGNED_INT_8_8_8_8_REV, 4, {8, 8, 8, 8}, 4, true},
    PackedType{GL_UNSIGNED_INT_10_10_10_2, 4, {10, 10, 10, 2}, 4, false},
    PackedType{GL_UNSIGNED_INT_2_10_10_10_REV, 4, {2, 10, 10, 10}, 4, true},
};

const PackedType* find_packed(GLenum type) {
  for (const PackedType& p : kPackedTypes)
    if (p.type == type) return &p;
  return nullptr;
}

int scalar_type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(GLenum format) {
  switch (format) {
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT:
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
      return 1;
    default:
      return 0;
  }
}

// The components of `format`, in memory order, from an RGBA colour.
int components_of(GLenum format, Vec4 c, bool clamp, std::array<float, 4>& out) {
  auto luminance = [&] {
    float l = c.x + c.y + c.z;  // spec §4.3.2: L = R + G + B
    return clamp ? std::clamp(l, 0.0f, 1.0f) : l;
  };
  switch (format) {
    case GL_RGBA:
      out = {c.x, c.y, c.z, c.w};
      return 4;
    case GL_BGRA:
      out = {c.z, c.y, c.x, c.w};
      return 4;
    case GL_RGB:
      out = {c.x, c.y, c.z, 0};
      return 3;
    case GL_BGR:
      out = {c.z, c.y, c.x, 0};
      return 3;
    case GL_RED:
      out[0] = c.x;
      return 1;
    case GL_GREEN:
      out[0] = c.y;
      return 1;
    case GL_BLUE:
      out[0] = c.z;
      return 1;
    case GL_ALPHA:
      out[0] = c.w;
      return 1;
    case GL_LUMINANCE:
      out[0] = luminance();
      return 1;
    case GL_LUMINANCE_ALPHA:
      out[0] = luminance();
      out[1] = c.w;
      return 2;
    default:
      return 0;
  }
}

// Float → integer component (spec §2.14.9 / table 2.9 inverted; unsigned
// types map [0,1] to [0, 2^b − 1], signed types [−1,1] to [−(2^(b−1) − 1),
// 2^(b−1) − 1]), rounding to nearest as Mesa does.
double quantise(float value, double max, bool is_signed) {
  double v = std::isnan(value) ? 0.0 : static_cast<double>(value);
  v = std::clamp(v, is_signed ? -1.0 : 0.0, 1.0);
  return std::round(v * max);
}

void store_scalar(unsigned char* p, GLenum type, float value, bool swap) {
  unsigned char bytes[4];
  int size = scalar_type_bytes(type);
  switch (type) {
    case GL_UNSIGNED_BYTE:
      bytes[0] = static_cast<uint8_t>(quantise(value, 255.0, false));
      break;
    case GL_BYTE:
      bytes[0] = static_cast<uint8_t>(static_cast<int8_t>(quantise(value, 127.0, true)));
      break;
    case GL_UNSIGNED_SHORT: {
      auto v = static_cast<uint16_t>(quantise(value, 65535.0, false));
      std::memcpy(bytes, &v, 2);
      break;
    }
    case GL_SHORT: {
      auto v = static_cast<int16_t>(quantise(value, 32767.0, true));
      std::memcpy(bytes, &v, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      auto v = static_cast<uint32_t>(quantise(value, 4294967295.0, false));
      std::memcpy(bytes, &v, 4);
      break;
    }
    case GL_INT: {
      auto v = static_cast<int32_t>(quantise(value, 2147483647.0, true));
      std::memcpy(bytes, &v, 4);
      break;
    }
    default:  // GL_FLOAT
      std::memcpy(bytes, &value, 4);
      break;
  }
  if (swap) std::reverse(bytes, bytes + size);
  std::memcpy(p, bytes, static_cast<size_t>(size));
}

void store_packed(unsigned char* p, const PackedType& packed, const std::array<float, 4>& values,
                  bool swap) {
  uint32_t word = 0;
  int shift = 0;
  // Fields from the least significant end: the last listed field, or the
  // first component for the _REV types.
  for (int f = packed.fields - 1; f >= 0; --f) {
    int width = packed.widths[static_cast<size_t>(f)];
    int component = packed.reversed ? packed.fields - 1 - f : f;
    auto q = static_cast<uint32_t>(
        quantise(values[static_cast<size_t>(component)], (1u << width) - 1.0, false));
    word |= q << shift;
    shift += width;
  }
  unsigned char bytes[4];
  if (packed.bytes == 1) {
    bytes[0] = static_cast<uint8_t>(word);
  } else if (packed.bytes == 2) {
    auto v = static_cast<uint16_t>(word);
    std::memcpy(bytes, &v, 2);
  } else {
    std::memcpy(bytes, &word, 4);
  }
  if (swap) std::reverse(bytes, bytes + packed.bytes);
  std::memcpy(p, bytes, static_cast<size_t>(packed.bytes));
}

}  // namespace

GLenum validate_read(const Context& context, const ReadRequest& r) {
  if (r.width < 0 || r.height < 0) return GL_INVALID_VALUE;
  int components = component_count(r.format);
  const PackedType* packed = find_packed(r.type);
  if (components == 0) return GL_INVALID_ENUM;
  if (!packed && scalar_type_bytes(r.type) == 0) return GL_INVALID_ENUM;  // GL_BITMAP too
  if (packed) {
    bool rgb = r.format == GL_RGB || r.format == GL_BGR;
    bool rgba = r.format == GL_RGBA || r.format == GL_BGRA;
    if (!(packed->fields == 3 ? rgb : rgba)) return GL_INVALID_OPERATION;
  }
  // No colour-index or stencil buffers to read from.
  if (r.format == GL_COLOR_INDEX || r.format == GL_STENCIL_INDEX) return GL_INVALID_OPERATION;
  if (r.format == GL_DEPTH_COMPONENT) {
    if (context.framebuffer.depth.bits == 0) return GL_INVALID_OPERATION;
  } else if (context.state.pixel.read_buffer == GL_NONE) {
    return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

PixelLayout pixel_layout(GLenum format, GLenum type, GLsizei width, const PixelStoreModes& modes) {
  PixelLayout layout;
  if (const PackedType* packed = find_packed(type)) {
    layout.bytes_per_element = static_cast<size_t>(packed->bytes);
    layout.elements_per_pixel = 1;
  } else {
    layout.bytes_per_element = static_cast<size_t>(scalar_type_bytes(type));
    layout.elements_per_pixel = component_count(format);
  }
  size_t pixel_bytes = layout.bytes_per_element * static_cast<size_t>(layout.elements_per_pixel);
  size_t row_pixels = static_cast<size_t>(modes.row_length > 0 ? modes.row_length : width);
  size_t alignment = static_cast<size_t>(modes.alignment);
  size_t row_bytes = pixel_bytes * row_pixels;
  // Elements at least as large as the alignment need no padding.
  if (layout.bytes_per_element < alignment)
    row_bytes = (row_bytes + alignment - 1) / alignment * alignment;
  layout.row_stride = row_bytes;
  layout.first_pixel = static_cast<size_t>(modes.skip_rows) * row_bytes +
                       static_cast<size_t>(modes.skip_pixels) * pixel_bytes;
  return layout;
}

void pack_pixels(const pipeline::Framebuffer& framebuffer, const ReadRequest& r,
                 const PixelStoreModes& modes, void* pixels) {
  PixelLayout layout = pixel_layout(r.format, r.type, r.width, modes);
  const PackedType* packed = find_packed(r.type);
  size_t pixel_bytes = layout.bytes_per_element * static_cast<size_t>(layout.elements_per_pixel);
  raster::PixelRect bounds = framebuffer.bounds();
  // The part of the request inside the framebuffer, in 64 bits (x + width may overflow).
  int64_t i_begin = std::max<int64_t>(0, int64_t{bounds.x_begin} - r.x);
  int64_t i_end = std::min<int64_t>(r.width, int64_t{bounds.x_end} - r.x);
  int64_t j_begin = std::max<int64_t>(0, int64_t{bounds.y_begin} - r.y);
  int64_t j_end = std::min<int64_t>(r.height, int64_t{bounds.y_end} - r.y);
  bool clamp = r.type != GL_FLOAT;
  bool swap = modes.swap_bytes;
  auto* base = static_cast<unsigned char*>(pixels) + layout.first_pixel;
  for (int64_t j = j_begin; j < j_end; ++j) {
    unsigned char* row = base + static_cast<size_t>(j) * layout.row_stride;
    int y = static_cast<int>(r.y + j);
    for (int64_t i = i_begin; i < i_end; ++i) {
      int x = static_cast<int>(r.x + i);
      unsigned char* p = row + static_cast<size_t>(i) * pixel_bytes;
      std::array<float, 4> values{};
      int n = 1;
      if (r.format == GL_DEPTH_COMPONENT)
        values[0] = pipeline::read_depth(framebuffer.depth, x, y);
      else
        n = components_of(r.format, pipeline::read_color(framebuffer.color, x, y), clamp, values);
      if (packed) {
        store_packed(p, *packed, values, swap);
        continue;
      }
      for (int k = 0; k < n; ++k)
        store_scalar(p + static_cast<size_t>(k) * layout.bytes_per_element, r.type,
                     values[static_cast<size_t>(k)], swap);
    }
  }
}

}  // namespace candela::gl
