// Unpacking client images (spec 1.5 §3.6.4): the mirror of pack_pixels in
// pixel_transfer.cpp, sharing its layout rules (pixel_layout) and its
// table of packed types. Conversions as Mesa's (OSMesa probe, one pixel of
// every type and format drawn and read back): unsigned integers c / (2^n −
// 1), signed ones max(c / (2^(n−1) − 1), −1), packed fields f / (2^w − 1),
// floats as given; then the pixel transfer (gl/pixel_transfer_ops.hpp),
// whose last step clamps to [0, 1] (NaN to 0).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "gl/pixel_transfer.hpp"
#include "gl/pixel_transfer_ops.hpp"

namespace candela::gl {
namespace {

// Bytes of one element read in the client's byte order.
uint32_t load_element(const unsigned char* p, int size, bool swap) {
  unsigned char bytes[4] = {};
  std::memcpy(bytes, p, static_cast<size_t>(size));
  if (swap) std::reverse(bytes, bytes + size);
  uint32_t v = 0;
  if (size == 1) v = bytes[0];
  if (size == 2) {
    uint16_t s;
    std::memcpy(&s, bytes, 2);
    v = s;
  }
  if (size == 4) std::memcpy(&v, bytes, 4);
  return v;
}

float element_to_float(uint32_t bits, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return static_cast<float>(bits) / 255.0f;
    case GL_BYTE:
      return std::max(static_cast<float>(static_cast<int8_t>(bits)) / 127.0f, -1.0f);
    case GL_UNSIGNED_SHORT:
      return static_cast<float>(bits) / 65535.0f;
    case GL_SHORT:
      return std::max(static_cast<float>(static_cast<int16_t>(bits)) / 32767.0f, -1.0f);
    case GL_UNSIGNED_INT:
      return static_cast<float>(static_cast<double>(bits) / 4294967295.0);
    case GL_INT:
      return static_cast<float>(
          std::max(static_cast<double>(static_cast<int32_t>(bits)) / 2147483647.0, -1.0));
    default: {  // GL_FLOAT
      float f;
      std::memcpy(&f, &bits, 4);
      return f;
    }
  }
}

// The components of one pixel in format order (c[0] the first the format names).
std::array<float, 4> load_components(const unsigned char* p, const UnpackRequest& r,
                                     const PixelLayout& layout, bool swap) {
  std::array<float, 4> c{};
  if (const PackedTypeFields* packed = packed_type_fields(r.type)) {
    const uint32_t word = load_element(p, packed->bytes, swap);
    int shift = 0;
    for (int f = packed->fields - 1; f >= 0; --f) {
      const int width = packed->widths[static_cast<size_t>(f)];
      const int component = packed->reversed ? packed->fields - 1 - f : f;
      const uint32_t max = (1u << width) - 1u;
      c[static_cast<size_t>(component)] =
          static_cast<float>((word >> shift) & max) / static_cast<float>(max);
      shift += width;
    }
    return c;
  }
  const int size = static_cast<int>(layout.bytes_per_element);
  for (int k = 0; k < layout.elements_per_pixel; ++k)
    c[static_cast<size_t>(k)] =
        element_to_float(load_element(p + static_cast<size_t>(k * size), size, swap), r.type);
  return c;
}

// Format-order components to RGBA (the missing ones 0, alpha 1).
Vec4 to_rgba(GLenum format, const std::array<float, 4>& c) {
  Vec4 v{0, 0, 0, 1};
  switch (format) {
    case GL_RED:
      v.x = c[0];
      break;
    case GL_GREEN:
      v.y = c[0];
      break;
    case GL_BLUE:
      v.z = c[0];
      break;
    case GL_ALPHA:
      v.w = c[0];
      break;
    case GL_LUMINANCE:
      v = {c[0], c[0], c[0], 1};
      break;
    case GL_LUMINANCE_ALPHA:
      v = {c[0], c[0], c[0], c[1]};
      break;
    case GL_RGB:
      v = {c[0], c[1], c[2], 1};
      break;
    case GL_BGR:
      v = {c[2], c[1], c[0], 1};
      break;
    case GL_BGRA:
      v = {c[2], c[1], c[0], c[3]};
      break;
    default:  // GL_RGBA
      v = {c[0], c[1], c[2], c[3]};
      break;
  }
  return v;
}

// Whether every value of `type` converts into [0, 1] (§3.6.4, table 3.8):
// the unsigned and packed types; signed types reach −1, floats anything.
bool unsigned_type(GLenum type) {
  return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT ||
         packed_type_fields(type) != nullptr;
}

// A stencil index of a scalar type: the integer as stored; a float
// truncated toward zero (clamped, NaN 0).
uint32_t element_to_index(uint32_t bits, GLenum type) {
  switch (type) {
    case GL_BYTE:
      return static_cast<uint32_t>(static_cast<int32_t>(static_cast<int8_t>(bits)));
    case GL_SHORT:
      return static_cast<uint32_t>(static_cast<int32_t>(static_cast<int16_t>(bits)));
    case GL_FLOAT: {
      float f;
      std::memcpy(&f, &bits, 4);
      if (!(std::fabs(f) < 2147483648.0f)) return 0;
      return static_cast<uint32_t>(static_cast<int32_t>(f));
    }
    default:
      return bits;
  }
}

void unpack_indices(const UnpackRequest& r, const PixelStoreModes& modes, const void* pixels,
                    UnpackedImage& image) {
  image.stencil = r.format == GL_STENCIL_INDEX;
  image.color_index = r.format == GL_COLOR_INDEX;
  image.indices.resize(static_cast<size_t>(r.width) * static_cast<size_t>(r.height));
  const auto* bytes = static_cast<const unsigned char*>(pixels);
  const PixelLayout layout = pixel_layout(r.format, r.type, r.width, modes);
  for (int j = 0; j < r.height; ++j)
    for (int i = 0; i < r.width; ++i) {
      uint32_t index = 0;
      if (r.type == GL_BITMAP) {
        const BitAddress a = bitmap_address(modes, r.width, j, i);
        index = (bytes[a.byte] >> a.bit) & 1u;
      } else {
        const int size = static_cast<int>(layout.bytes_per_element);
        const unsigned char* p = bytes + layout.first_pixel +
                                 static_cast<size_t>(j) * layout.row_stride +
                                 static_cast<size_t>(i) * layout.bytes_per_element;
        index = element_to_index(load_element(p, size, modes.swap_bytes), r.type);
      }
      image
          .indices[static_cast<size_t>(j) * static_cast<size_t>(r.width) + static_cast<size_t>(i)] =
          index;
    }
}

}  // namespace

GLenum validate_unpack(const UnpackRequest& r) {
  if (r.width < 0 || r.height < 0) return GL_INVALID_VALUE;
  const PackedTypeFields* packed = packed_type_fields(r.type);
  if (format_components(r.format) == 0) return GL_INVALID_ENUM;
  if (r.type == GL_BITMAP)
    return r.format == GL_COLOR_INDEX || r.format == GL_STENCIL_INDEX ? GL_NO_ERROR
                                                                      : GL_INVALID_ENUM;
  if (!packed && scalar_type_size(r.type) == 0) return GL_INVALID_ENUM;
  if (packed) {
    const bool rgb = r.format == GL_RGB;  // table 3.8: the 3-field types match RGB only
    const bool rgba = r.format == GL_RGBA || r.format == GL_BGRA;
    if (!(packed->fields == 3 ? rgb : rgba)) return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

UnpackedImage unpack_pixels(const UnpackRequest& r, const PixelStoreModes& modes,
                            const void* pixels) {
  UnpackedImage image;
  if (!pixels || r.width <= 0 || r.height <= 0) return image;
  image.width = r.width;
  image.height = r.height;
  if (r.format == GL_STENCIL_INDEX || r.format == GL_COLOR_INDEX) {
    unpack_indices(r, modes, pixels, image);
    return image;
  }
  image.depth = r.format == GL_DEPTH_COMPONENT;
  image.in_unit_range = unsigned_type(r.type);
  const size_t count = static_cast<size_t>(r.width) * static_cast<size_t>(r.height);
  if (image.depth)
    image.depths.resize(count);
  else
    image.colors.resize(count);
  const PixelLayout layout = pixel_layout(r.format, r.type, r.width, modes);
  const size_t pixel_bytes =
      layout.bytes_per_element * static_cast<size_t>(layout.elements_per_pixel);
  const auto* base = static_cast<const unsigned char*>(pixels) + layout.first_pixel;
  // The common image, RGBA bytes: the same values (byte / 255) by a table,
  // without the per-pixel dispatch on format and type.
  if (r.format == GL_RGBA && r.type == GL_UNSIGNED_BYTE) {
    std::array<float, 256> unit{};
    for (size_t v = 0; v < unit.size(); ++v) unit[v] = element_to_float(uint32_t(v), r.type);
    for (int j = 0; j < r.height; ++j) {
      const unsigned char* p = base + static_cast<size_t>(j) * layout.row_stride;
      Vec4* out = image.colors.data() + static_cast<size_t>(j) * static_cast<size_t>(r.width);
      for (int i = 0; i < r.width; ++i, p += 4)
        out[i] = {unit[p[0]], unit[p[1]], unit[p[2]], unit[p[3]]};
    }
    return image;
  }
  for (int j = 0; j < r.height; ++j) {
    const unsigned char* row = base + static_cast<size_t>(j) * layout.row_stride;
    for (int i = 0; i < r.width; ++i) {
      const std::array<float, 4> c =
          load_components(row + static_cast<size_t>(i) * pixel_bytes, r, layout, modes.swap_bytes);
      const size_t index =
          static_cast<size_t>(j) * static_cast<size_t>(r.width) + static_cast<size_t>(i);
      if (image.depth)
        image.depths[index] = c[0];
      else
        image.colors[index] = to_rgba(r.format, c);
    }
  }
  return image;
}

bool needs_transfer(const PixelTransferState& transfer, const UnpackedImage& image) {
  if (image.color_index) return true;
  if (image.stencil) return !stencil_transfer_is_identity(transfer);
  if (image.depth) return !image.in_unit_range || !depth_transfer_is_identity(transfer);
  return !image.in_unit_range || !color_transfer_is_identity(transfer);
}

void apply_transfer(const PixelTransferState& transfer, UnpackedImage& image, int stencil_bits) {
  if (!needs_transfer(transfer, image)) return;
  if (image.stencil) {
    transfer_stencil(transfer, image.indices, stencil_bits);
    return;
  }
  if (image.color_index) {
    image.colors.resize(image.indices.size());
    indices_to_colors(transfer, image.indices, image.colors);
    image.indices = {};
    image.color_index = false;
  } else if (image.depth) {
    transfer_depths(transfer, image.depths);
  } else {
    transfer_colors(transfer, image.colors);
  }
  image.in_unit_range = true;
}

}  // namespace candela::gl
