#include "gl/texture_upload.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <new>
#include <optional>

#include "gl/pixel_transfer.hpp"
#include "gl/pixel_transfer_ops.hpp"
#include "gl/texture_formats.hpp"

namespace candela::gl {
namespace {

// Rows unpacked at a time: the unpacked floats of a band (16 bytes a
// pixel) stay near a megabyte.
constexpr int64_t kBandPixels = int64_t{1} << 16;

uint32_t unit_to_byte(float v) {
  // The components are already clamped to [0, 1] (NaN to 0) by the transfer.
  return static_cast<uint32_t>(std::lround(v * 255.0f));
}

uint32_t rgba8_of(Vec4 c) {
  return pack_rgba8(unit_to_byte(c.x), unit_to_byte(c.y), unit_to_byte(c.z), unit_to_byte(c.w));
}

// Where component k of a GL_UNSIGNED_BYTE pixel of `format` goes in RGBA
// (-1: nowhere), and how many bytes a pixel has; nothing for formats the
// byte path does not take.
struct ByteFormat {
  int bytes;
  std::array<int, 4> channel;  // the RGBA channel of each byte
  bool luminance;              // byte 0 fills R, G and B
};
std::optional<ByteFormat> byte_format(GLenum format) {
  switch (format) {
    case GL_RGBA:
      return ByteFormat{4, {0, 1, 2, 3}, false};
    case GL_BGRA:
      return ByteFormat{4, {2, 1, 0, 3}, false};
    case GL_RGB:
      return ByteFormat{3, {0, 1, 2, -1}, false};
    case GL_BGR:
      return ByteFormat{3, {2, 1, 0, -1}, false};
    case GL_LUMINANCE:
      return ByteFormat{1, {0, -1, -1, -1}, true};
    case GL_LUMINANCE_ALPHA:
      return ByteFormat{2, {0, 3, -1, -1}, true};
    case GL_ALPHA:
      return ByteFormat{1, {3, -1, -1, -1}, false};
    default:
      return std::nullopt;
  }
}

// GL_UNSIGNED_BYTE images straight to RGBA8: the values the general path
// gives (c / 255 unpacked, then rounded back to c), without the floats.
void unpack_bytes(const ByteFormat& f, GLenum format, const PixelStoreModes& modes,
                  const void* pixels, TexelRectangle& out) {
  const PixelLayout layout = pixel_layout(format, GL_UNSIGNED_BYTE, out.width, modes);
  const auto* base = static_cast<const unsigned char*>(pixels) + layout.first_pixel;
  bool has_alpha = false;
  for (int k = 0; k < f.bytes; ++k) has_alpha = has_alpha || f.channel[static_cast<size_t>(k)] == 3;
  const uint32_t missing = has_alpha ? 0u : 0xFF000000u;  // absent alpha is 1
  for (int j = 0; j < out.height; ++j) {
    const unsigned char* p = base + static_cast<size_t>(j) * layout.row_stride;
    uint32_t* row = out.rgba.data() + static_cast<size_t>(j) * static_cast<size_t>(out.width);
    // RGBA bytes are the stored texels already on a little-endian machine.
    if (format == GL_RGBA && std::endian::native == std::endian::little) {
      std::memcpy(row, p, static_cast<size_t>(out.width) * 4);
      continue;
    }
    for (int i = 0; i < out.width; ++i, p += f.bytes) {
      uint32_t texel = missing;
      for (int k = 0; k < f.bytes; ++k)
        texel |= uint32_t{p[k]} << (8 * f.channel[static_cast<size_t>(k)]);
      if (f.luminance) texel |= (texel & 0xFFu) * 0x0101u << 8;
      row[i] = texel;
    }
  }
}

}  // namespace

GLenum validate_texel_format(GLenum format, GLenum type) {
  if (GLenum error = validate_unpack({0, 0, format, type})) return error;
  // GL_BITMAP is an index type: with a depth format GL_INVALID_ENUM, with
  // a stencil one (an index format, just not a colour one) the
  // GL_INVALID_OPERATION of any stencil image, as Mesa orders them.
  if (format == GL_STENCIL_INDEX) return GL_INVALID_OPERATION;
  if (format == GL_DEPTH_COMPONENT)
    return type == GL_BITMAP ? GL_INVALID_ENUM : GL_INVALID_OPERATION;
  if (type == GL_BITMAP && format != GL_COLOR_INDEX) return GL_INVALID_ENUM;
  return GL_NO_ERROR;
}

TexelUpload unpack_texels(int width, int height, GLenum format, GLenum type,
                          const PixelStoreModes& modes, const void* pixels,
                          const PixelTransferState* transfer, std::vector<uint32_t> storage) {
  TexelUpload upload;
  if (!pixels) {
    upload.null_data = true;
    return upload;
  }
  if (width <= 0 || height <= 0) return upload;  // no texels to read
  if (int64_t{width} * height > kMaxTextureTexels) {
    upload.error = GL_OUT_OF_MEMORY;
    return upload;
  }
  try {
    if (!transfer) {
      upload.untransferred = std::make_shared<const UnpackedImage>(
          unpack_pixels({width, height, format, type}, modes, pixels));
      return upload;
    }
    upload.texels.width = width;
    upload.texels.height = height;
    upload.texels.rgba = std::move(storage);
    upload.texels.rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
    if (const std::optional<ByteFormat> bytes = byte_format(format);
        bytes && type == GL_UNSIGNED_BYTE && color_transfer_is_identity(*transfer)) {
      unpack_bytes(*bytes, format, modes, pixels, upload.texels);
      return upload;
    }
    const int band_rows =
        static_cast<int>(std::clamp<int64_t>(kBandPixels / std::max(width, 1), 1, height));
    for (int row = 0; row < height; row += band_rows) {
      const int rows = std::min(band_rows, height - row);
      PixelStoreModes band = modes;
      band.skip_rows += row;  // the same layout, starting `row` rows further
      UnpackedImage image = unpack_pixels({width, rows, format, type}, band, pixels);
      apply_transfer(*transfer, image);
      uint32_t* out = upload.texels.rgba.data() + static_cast<size_t>(row) * size_t(width);
      for (size_t i = 0; i < image.colors.size(); ++i) out[i] = rgba8_of(image.colors[i]);
    }
  } catch (const std::bad_alloc&) {
    upload = {};
    upload.error = GL_OUT_OF_MEMORY;
  }
  return upload;
}

TexelRectangle transfer_texels(const UnpackedImage& image, const PixelTransferState& transfer) {
  UnpackedImage transferred = image;
  apply_transfer(transfer, transferred);
  TexelRectangle texels;
  texels.width = image.width;
  texels.height = image.height;
  texels.rgba.resize(transferred.colors.size());
  for (size_t i = 0; i < texels.rgba.size(); ++i) texels.rgba[i] = rgba8_of(transferred.colors[i]);
  return texels;
}

TexelRectangle read_framebuffer_texels(const pipeline::Framebuffer& framebuffer, int x, int y,
                                       int width, int height, const PixelTransferState& transfer) {
  TexelRectangle texels;
  texels.width = width;
  texels.height = height;
  texels.rgba.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0u);
  const int64_t fb_width = framebuffer.width(), fb_height = framebuffer.height();
  std::vector<Vec4> row;
  for (int j = 0; j < height; ++j) {
    const int64_t wy = int64_t{y} + j;
    if (wy < 0 || wy >= fb_height) continue;
    const int i_begin = static_cast<int>(std::clamp<int64_t>(-int64_t{x}, 0, width));
    const int i_end = static_cast<int>(std::clamp<int64_t>(fb_width - x, 0, width));
    row.clear();
    for (int i = i_begin; i < i_end; ++i)
      row.push_back(pipeline::read_color(framebuffer.color, x + i, static_cast<int>(wy)));
    transfer_colors(transfer, row);  // the identity only clamps
    uint32_t* out = texels.rgba.data() + static_cast<size_t>(j) * size_t(width);
    for (int i = i_begin; i < i_end; ++i) out[i] = rgba8_of(row[static_cast<size_t>(i - i_begin)]);
  }
  return texels;
}

}  // namespace candela::gl
