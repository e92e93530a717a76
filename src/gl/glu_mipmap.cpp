// GLU 1.3 image scaling and mipmap building (GLU spec §3.1): gluScaleImage,
// gluBuild1DMipmaps, gluBuild2DMipmaps and the *MipmapLevels variants,
// written after the behaviour of SGI's reference GLU (which Mesa ships):
//
// - gluScaleImage is a box filter: each output pixel averages the input
//   area it covers (at least one input pixel wide when enlarging),
//   weighting partly covered pixels by the covered fraction, rounded; a box
//   past an edge wraps to the opposite one.
// - gluBuild*Mipmaps scales a non-power-of-two image to a near power of two
//   (SGI's nearestPower: the power of two nearest in the binary sense, 3 →
//   4, 5 → 4, 6 → 8) no larger than GL_MAX_TEXTURE_SIZE, then halves it
//   with a 2 × 2 box filter, (a + b + c + d + 2) / 4 per 8-bit component,
//   down to 1 × 1, loading each level with glTexImage*.
// - the *MipmapLevels variants take an image that is level `user_level`,
//   and load levels base_level … max_level only.
//
// Images pass through 8-bit RGBA (client data unpacked with the current
// unpack modes, gl/pixel_unpack.cpp), so 8-bit data is exact and wider
// types are rounded to 8 bits, as Candela's textures store them anyway.
// The levels are loaded through glTexImage*, so a display list being
// compiled records them, as with SGI's GLU. Return values: 0, or
// GLU_INVALID_VALUE (sizes, levels), GLU_INVALID_ENUM (format, type,
// target) or GLU_INVALID_OPERATION (a packed type of the wrong format).
#include "gl/glu_mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/limits.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/texture_formats.hpp"
#include "gl/texture_image_commands.hpp"
#include "gl/texture_upload.hpp"
// glu.h after gl_headers.hpp, which sets GL_GLEXT_PROTOTYPES for gl.h.
#include <GL/glu.h>

namespace candela::gl {

GLint glu_error_of(GLenum format, GLenum type) {
  switch (validate_texel_format(format, type)) {
    case GL_NO_ERROR:
      return 0;
    case GL_INVALID_OPERATION:
      return GLU_INVALID_OPERATION;
    default:
      return GLU_INVALID_ENUM;
  }
}

// A box reaching past the image's edge reads the opposite edge, as SGI's.
int glu_wrap_index(double position, int size) {
  const int i = static_cast<int>(position) % size;
  return i < 0 ? i + size : i;
}

namespace {

// Area-weighted box filter over RGBA8, one output pixel at a time.
TexelRectangle box_scale(const TexelRectangle& in, int width, int height) {
  TexelRectangle out;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  const double sx = double(in.width) / width, sy = double(in.height) / height;
  // The half-width of the box: half the step when shrinking, half a pixel
  // when enlarging.
  const double hx = std::max(sx, 1.0) / 2, hy = std::max(sy, 1.0) / 2;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double cx = sx * (i + 0.5), cy = sy * (j + 0.5);
      double totals[4] = {0, 0, 0, 0}, area = 0;
      for (double y = cy - hy; y < cy + hy - 1e-9;) {
        const double y_next = std::min(std::floor(y) + 1, cy + hy);
        const int row = glu_wrap_index(std::floor(y), in.height);
        for (double x = cx - hx; x < cx + hx - 1e-9;) {
          const double x_next = std::min(std::floor(x) + 1, cx + hx);
          const int column = glu_wrap_index(std::floor(x), in.width);
          const double weight = (x_next - x) * (y_next - y);
          const uint32_t texel =
              in.rgba[static_cast<size_t>(row) * size_t(in.width) + static_cast<size_t>(column)];
          for (int k = 0; k < 4; ++k) totals[k] += weight * ((texel >> (8 * k)) & 0xFFu);
          area += weight;
          x = x_next;
        }
        y = y_next;
      }
      uint32_t texel = 0;
      for (int k = 0; k < 4; ++k)
        texel |= static_cast<uint32_t>(std::min(255.0, (totals[k] + 0.5) / area)) << (8 * k);
      out.rgba[static_cast<size_t>(j) * size_t(width) + static_cast<size_t>(i)] = texel;
    }
  return out;
}

}  // namespace

// SGI's nearestPower: halve until 1 (→ that power) or 3 (→ twice it).
int nearest_power(int value) {
  int power = 1;
  while (value > 1) {
    if (value == 3) return power * 4;
    value >>= 1;
    power *= 2;
  }
  return power;
}

int floor_log2(int value) {
  int log = 0;
  while (value > 1) value >>= 1, ++log;
  return log;
}

namespace {

TexelRectangle halve(const TexelRectangle& in, bool one_d) {
  pipeline::TextureLevel level{in.width, in.height, 0, in.rgba};
  pipeline::TextureLevel half = halve_texture_level(
      level, one_d ? pipeline::TextureTarget::k1d : pipeline::TextureTarget::k2d);
  return {half.width, half.height, std::move(half.texels)};
}

// Loads one level with the default unpack modes (restored after).
void load_level(Context& c, bool one_d, GLenum target, int level, GLint internal_format,
                const TexelRectangle& image) {
  const PixelStoreModes saved = c.client.pixel_store.unpack;
  c.client.pixel_store.unpack = PixelStoreModes{};
  if (one_d)
    glTexImage1D(target, level, internal_format, image.width, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 image.rgba.data());
  else
    glTexImage2D(target, level, internal_format, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, image.rgba.data());
  c.client.pixel_store.unpack = saved;
}

struct MipmapRequest {
  bool one_d = false;
  GLenum target = GL_TEXTURE_2D;
  GLint internal_format = GL_RGBA;
  int width = 0, height = 1;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  int user_level = 0, base_level = 0, max_level = 1000;
  bool fit_power_of_two = true;  // gluBuild*Mipmaps, not the *Levels variants
};

GLint build_mipmaps(const MipmapRequest& r, const void* data) {
  Context* context = entry_context();
  if (!context) return GLU_INVALID_OPERATION;
  const GLenum expected = r.one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D;
  if (r.target != expected) return GLU_INVALID_ENUM;
  if (r.width < 1 || r.height < 1) return GLU_INVALID_VALUE;
  if (GLint error = glu_error_of(r.format, r.type)) return error;
  if (!data) return 0;
  if (int64_t{r.width} * r.height > kMaxTextureTexels) return GLU_OUT_OF_MEMORY;
  TexelUpload upload =
      unpack_texels(r.width, r.height, r.format, r.type, context->client.pixel_store.unpack, data,
                    &kIdentityPixelTransfer);
  if (upload.error) return GLU_OUT_OF_MEMORY;
  TexelRectangle image = std::move(upload.texels);
  if (r.fit_power_of_two) {
    const int w = std::min(nearest_power(r.width), kMaxTextureSize);
    const int h = r.one_d ? 1 : std::min(nearest_power(r.height), kMaxTextureSize);
    if (w != image.width || h != image.height) image = box_scale(image, w, h);
  }
  const int levels = r.user_level + floor_log2(std::max(image.width, image.height));
  const int max_level = r.fit_power_of_two ? levels : r.max_level;
  if (r.base_level < r.user_level || r.base_level > max_level || max_level > levels)
    return GLU_INVALID_VALUE;
  for (int level = r.user_level;; ++level) {
    if (level >= r.base_level)
      load_level(*context, r.one_d, r.target, level, r.internal_format, image);
    if ((image.width == 1 && image.height == 1) || level >= max_level) break;
    image = halve(image, r.one_d);
  }
  return 0;
}

GLint scale_image(GLenum format, GLsizei width_in, GLsizei height_in, GLenum type_in,
                  const void* data_in, GLsizei width_out, GLsizei height_out, GLenum type_out,
                  void* data_out) {
  Context* context = entry_context();
  if (!context) return GLU_INVALID_OPERATION;
  if (width_in < 0 || height_in < 0 || width_out < 0 || height_out < 0) return GLU_INVALID_VALUE;
  if (GLint error = glu_error_of(format, type_in)) return error;
  if (GLint error = glu_error_of(format, type_out)) return error;
  if (width_in == 0 || height_in == 0 || width_out == 0 || height_out == 0) return 0;
  if (!data_in || !data_out) return 0;
  if (int64_t{width_in} * height_in > kMaxTextureTexels ||
      int64_t{width_out} * height_out > kMaxTextureTexels)
    return GLU_OUT_OF_MEMORY;
  TexelUpload upload =
      unpack_texels(width_in, height_in, format, type_in, context->client.pixel_store.unpack,
                    data_in, &kIdentityPixelTransfer);
  if (upload.error) return GLU_OUT_OF_MEMORY;
  TexelRectangle out = box_scale(upload.texels, width_out, height_out);
  // Luminance was unpacked to R = G = B; packing sums R + G + B (§4.3.2),
  // so keep L in R alone.
  if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA)
    for (uint32_t& texel : out.rgba) texel &= 0xFF0000FFu;
  pipeline::Framebuffer source;
  source.color = {out.rgba.data(), width_out, height_out, 0, true, pipeline::ColorFormat::kRgba8};
  pack_pixels(source, {0, 0, width_out, height_out, format, type_out},
              context->client.pixel_store.pack, data_out);
  return 0;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

GLAPI GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei w_in, GLsizei h_in, GLenum type_in,
                                     const void* data_in, GLsizei w_out, GLsizei h_out,
                                     GLenum type_out, GLvoid* data_out) {
  return scale_image(format, w_in, h_in, type_in, data_in, w_out, h_out, type_out, data_out);
}
GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internal_format, GLsizei width,
                                         GLenum format, GLenum type, const void* data) {
  return build_mipmaps({true, target, internal_format, width, 1, format, type}, data);
}
GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internal_format, GLsizei width,
                                         GLsizei height, GLenum format, GLenum type,
                                         const void* data) {
  return build_mipmaps({false, target, internal_format, width, height, format, type}, data);
}
GLAPI GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internal_format, GLsizei width,
                                              GLenum format, GLenum type, GLint level, GLint base,
                                              GLint max, const void* data) {
  return build_mipmaps(
      {true, target, internal_format, width, 1, format, type, level, base, max, false}, data);
}
GLAPI GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internal_format, GLsizei width,
                                              GLsizei height, GLenum format, GLenum type,
                                              GLint level, GLint base, GLint max,
                                              const void* data) {
  return build_mipmaps(
      {false, target, internal_format, width, height, format, type, level, base, max, false}, data);
}

}  // extern "C"
