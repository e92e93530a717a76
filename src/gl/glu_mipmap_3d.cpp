// GLU 1.3's 3D mipmap builders (GLU spec §3.1): gluBuild3DMipmaps and
// gluBuild3DMipmapLevels, as the 2D ones of glu_mipmap.cpp after SGI's
// reference GLU (which Mesa ships):
//
// - gluBuild3DMipmaps scales a non-power-of-two volume to SGI's near power
//   of two on each axis (no larger than GL_MAX_3D_TEXTURE_SIZE) with a box
//   filter, each output texel the mean of the input volume it covers,
//   partly covered texels weighted by the covered fraction, computed as
//   SGI's in 16-bit units (a byte × 257) and truncated back to 8 bits
//   (its gluScaleImage3D; the 2D scaling rounds in 8 bits); then halves it
//   with a 2 × 2 × 2 box filter (an axis of 1 stays 1; the mean truncated,
//   as SGI's halveImage3D stores it) down to 1 × 1 × 1,
//   loading each level with glTexImage3D.
// - gluBuild3DMipmapLevels takes a volume that is level `user_level` and
//   loads levels base_level … max_level only.
//
// Volumes pass through 8-bit RGBA, unpacked with the current unpack modes
// (GL_UNPACK_IMAGE_HEIGHT and GL_UNPACK_SKIP_IMAGES included), and the
// levels go through glTexImage3D, so a display list being compiled
// records them. Return values: 0, GLU_INVALID_VALUE (sizes, levels),
// GLU_INVALID_ENUM (format, type, target), GLU_INVALID_OPERATION.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/glu_mipmap.hpp"
#include "gl/limits.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/texture_image_3d.hpp"
#include "gl/texture_upload.hpp"
// glu.h after gl_headers.hpp, which sets GL_GLEXT_PROTOTYPES for gl.h.
#include <GL/glu.h>

namespace candela::gl {
namespace {

using Volume = pipeline::TextureLevel;  // no border

// One output texel's box along one axis: the input texels it covers and
// the covered fraction of each.
struct AxisSpan {
  std::vector<std::pair<int, double>> taps;
};

// The boxes of `out_size` output texels over `in_size` input ones: half
// the step wide each side when shrinking, half a texel when enlarging.
std::vector<AxisSpan> axis_spans(int in_size, int out_size) {
  std::vector<AxisSpan> spans(static_cast<size_t>(out_size));
  const double step = double(in_size) / out_size, half = std::max(step, 1.0) / 2;
  for (int i = 0; i < out_size; ++i) {
    const double centre = step * (i + 0.5);
    for (double x = centre - half; x < centre + half - 1e-9;) {
      const double next = std::min(std::floor(x) + 1, centre + half);
      spans[static_cast<size_t>(i)].taps.emplace_back(glu_wrap_index(std::floor(x), in_size),
                                                      next - x);
      x = next;
    }
  }
  return spans;
}

Volume scale_volume(const Volume& in, int width, int height, int depth) {
  Volume out;
  out.width = width, out.height = height, out.depth = depth;
  out.texels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) *
                    static_cast<size_t>(depth));
  const std::vector<AxisSpan> xs = axis_spans(in.width, width), ys = axis_spans(in.height, height),
                              zs = axis_spans(in.depth, depth);
  size_t index = 0;
  for (const AxisSpan& z : zs)
    for (const AxisSpan& y : ys)
      for (const AxisSpan& x : xs) {
        std::array<double, 4> totals{};
        double volume = 0;
        for (const auto& [k, wz] : z.taps)
          for (const auto& [j, wy] : y.taps)
            for (const auto& [i, wx] : x.taps) {
              const uint32_t texel =
                  in.texels[(static_cast<size_t>(k) * size_t(in.height) + size_t(j)) *
                                size_t(in.width) +
                            size_t(i)];
              const double weight = wx * wy * wz;
              for (size_t c = 0; c < 4; ++c)
                totals[c] += weight * 257.0 * ((texel >> (8 * c)) & 0xFFu);
              volume += weight;
            }
        uint32_t texel = 0;
        for (size_t c = 0; c < 4; ++c) {
          const auto wide = static_cast<uint32_t>(std::min(65535.0, (totals[c] + 0.5) / volume));
          texel |= (wide >> 8) << (8 * c);
        }
        out.texels[index++] = texel;
      }
  return out;
}

// Loads one level with the default unpack modes (restored after).
void load_volume(Context& c, GLenum target, int level, GLint internal_format, const Volume& v) {
  const PixelStoreModes saved = c.client.pixel_store.unpack;
  c.client.pixel_store.unpack = PixelStoreModes{};
  glTexImage3D(target, level, internal_format, v.width, v.height, v.depth, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, v.texels.data());
  c.client.pixel_store.unpack = saved;
}

struct VolumeMipmapRequest {
  GLenum target = GL_TEXTURE_3D;
  GLint internal_format = GL_RGBA;
  int width = 0, height = 0, depth = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  int user_level = 0, base_level = 0, max_level = 1000;
  bool fit_power_of_two = true;  // gluBuild3DMipmaps, not gluBuild3DMipmapLevels
};

// The client's volume as RGBA8 (no pixel transfer, as SGI's GLU reads it).
std::optional<Volume> read_volume(Context& c, const VolumeMipmapRequest& r, const void* data) {
  const VolumeUpload upload =
      unpack_volume(r.width, r.height, r.depth, r.format, r.type, c.client.pixel_store.unpack, data,
                    &kIdentityPixelTransfer);
  if (upload.upload.error) return std::nullopt;
  Volume v;
  v.width = r.width, v.height = r.height, v.depth = r.depth;
  v.texels = gather_volume(upload.upload.texels, r.height, r.depth, upload.image_rows);
  return v;
}

GLint build_volume_mipmaps(const VolumeMipmapRequest& r, const void* data) {
  Context* context = entry_context();
  if (!context) return GLU_INVALID_OPERATION;
  if (r.target != GL_TEXTURE_3D) return GLU_INVALID_ENUM;
  if (r.width < 1 || r.height < 1 || r.depth < 1) return GLU_INVALID_VALUE;
  if (GLint error = glu_error_of(r.format, r.type)) return error;
  if (!data) return 0;
  if (int64_t{r.width} * r.height * r.depth > kMaxTextureTexels) return GLU_OUT_OF_MEMORY;
  std::optional<Volume> volume = read_volume(*context, r, data);
  if (!volume) return GLU_OUT_OF_MEMORY;
  if (r.fit_power_of_two) {
    auto fit = [](int n) { return std::min(nearest_power(n), kMax3dTextureSize); };
    const int w = fit(r.width), h = fit(r.height), d = fit(r.depth);
    if (w != r.width || h != r.height || d != r.depth) *volume = scale_volume(*volume, w, h, d);
  }
  const int levels =
      r.user_level + floor_log2(std::max({volume->width, volume->height, volume->depth}));
  const int max_level = r.fit_power_of_two ? levels : r.max_level;
  if (r.base_level < r.user_level || r.base_level > max_level || max_level > levels)
    return GLU_INVALID_VALUE;
  for (int level = r.user_level;; ++level) {
    if (level >= r.base_level) load_volume(*context, r.target, level, r.internal_format, *volume);
    if ((volume->width == 1 && volume->height == 1 && volume->depth == 1) || level >= max_level)
      break;
    *volume = halve_volume_level(*volume, /*round=*/false);
  }
  return 0;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internal_format, GLsizei width,
                                         GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                         const void* data) {
  return build_volume_mipmaps({target, internal_format, width, height, depth, format, type}, data);
}
GLAPI GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internal_format, GLsizei width,
                                              GLsizei height, GLsizei depth, GLenum format,
                                              GLenum type, GLint level, GLint base, GLint max,
                                              const void* data) {
  return build_volume_mipmaps(
      {target, internal_format, width, height, depth, format, type, level, base, max, false}, data);
}

}  // extern "C"
