// glTexImage3D's errors in the order of the 2D commands
// (texture_image_commands.cpp, Mesa's): inside glBegin, target, level,
// border, negative sizes, internal format, format and type, then the size
// limits (a proxy records none and reads back zeros).
#include "gl/texture_image_3d.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <new>

#include "gl/dispatch.hpp"
#include "gl/limits.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/texture_formats.hpp"
#include "gl/texture_image_commands.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {
namespace {

bool level_in_range(GLint level) {
  return level >= 0 && level < kMax3dTextureLevels;
}

// §3.8.1: each dimension at most GL_MAX_3D_TEXTURE_SIZE (halved per level)
// plus the border, and room for the border.
bool volume_size_ok(const TexImage3dArgs& a) {
  const int64_t limit = int64_t{kMax3dTextureSize >> a.level} + 2 * a.border;
  const std::array<GLsizei, 3> sizes{a.width, a.height, a.depth};
  return std::all_of(sizes.begin(), sizes.end(),
                     [&](GLsizei n) { return n >= 2 * a.border && n <= limit; });
}

GLenum validate(const TexImage3dArgs& a, bool& size_ok) {
  size_ok = true;
  if (a.target != GL_TEXTURE_3D && a.target != GL_PROXY_TEXTURE_3D) return GL_INVALID_ENUM;
  if (!level_in_range(a.level)) return GL_INVALID_VALUE;
  if (a.border != 0 && a.border != 1) return GL_INVALID_VALUE;
  if (a.width < 0 || a.height < 0 || a.depth < 0) return GL_INVALID_VALUE;
  if (!base_format_of(a.internal_format)) return GL_INVALID_VALUE;
  if (GLenum error = validate_texel_format(a.format, a.type)) return error;
  size_ok = volume_size_ok(a);
  return size_ok || a.target == GL_PROXY_TEXTURE_3D ? GL_NO_ERROR : GLenum{GL_INVALID_VALUE};
}

int64_t texel_count(GLsizei width, GLsizei height, GLsizei depth) {
  return int64_t{width} * height * depth;
}

}  // namespace

std::vector<uint32_t> gather_volume(const TexelRectangle& rows, int height, int depth,
                                    int image_rows) {
  const auto row_texels = static_cast<size_t>(rows.width);
  if (image_rows == height) return rows.rgba;
  std::vector<uint32_t> out(row_texels * static_cast<size_t>(height) * static_cast<size_t>(depth));
  for (int k = 0; k < depth; ++k)
    for (int j = 0; j < height; ++j) {
      const size_t from = (static_cast<size_t>(k) * static_cast<size_t>(image_rows) + size_t(j));
      const size_t to = static_cast<size_t>(k) * static_cast<size_t>(height) + size_t(j);
      std::copy_n(rows.rgba.begin() + static_cast<ptrdiff_t>(from * row_texels), row_texels,
                  out.begin() + static_cast<ptrdiff_t>(to * row_texels));
    }
  return out;
}

namespace {

// The upload's texels after the pixel transfer of this execution (a
// display list defers it, §5.4), image after image.
std::vector<uint32_t> volume_texels(const Context& c, const VolumeUpload& v, int height,
                                    int depth) {
  const TexelUpload& u = v.upload;
  if (u.untransferred)
    return gather_volume(transfer_texels(*u.untransferred, c.state.pixel.transfer), height, depth,
                         v.image_rows);
  return gather_volume(u.texels, height, depth, v.image_rows);
}

void set_proxy_level(Context& c, const TexImage3dArgs& a, bool size_ok) {
  ProxyTexture& proxy = c.textures.proxy_3d;
  const auto index = static_cast<size_t>(a.level);
  if (proxy.levels.size() <= index) proxy.levels.resize(index + 1);
  ProxyTextureLevel& level = proxy.levels[index];
  level = {};
  if (!size_ok) return;  // a proxy too large reads back as all zeros
  level.width = a.width;
  level.height = a.height;
  level.depth = a.depth;
  level.border = a.border;
  level.format = {a.internal_format, *base_format_of(a.internal_format)};
}

void regenerate_mipmaps(TextureObject& object, GLint level) {
  if (object.parameters.generate_mipmap && level == object.parameters.base_level)
    generate_mipmaps(object);
}

}  // namespace

GLenum validate_tex_image_3d(const TexImage3dArgs& a) {
  bool size_ok = true;
  return validate(a, size_ok);
}

VolumeUpload unpack_volume(int width, int height, int depth, GLenum format, GLenum type,
                           const PixelStoreModes& modes, const void* pixels,
                           const PixelTransferState* transfer) {
  VolumeUpload v;
  v.image_rows = modes.image_height > 0 ? modes.image_height : height;
  if (width == 0 || height == 0 || depth == 0) {
    v.image_rows = height;
    v.upload.null_data = pixels == nullptr;
    v.upload.texels.width = width;
    return v;
  }
  const int64_t rows = int64_t{depth - 1} * v.image_rows + height;
  const int64_t skip_rows = int64_t{modes.skip_rows} + int64_t{modes.skip_images} * v.image_rows;
  if (rows * width > kMaxTextureTexels || skip_rows > INT_MAX) {
    v.upload.error = GL_OUT_OF_MEMORY;
    return v;
  }
  PixelStoreModes slices = modes;
  slices.skip_rows = static_cast<GLint>(skip_rows);
  v.upload = unpack_texels(width, static_cast<int>(rows), format, type, slices, pixels, transfer);
  return v;
}

void tex_image_3d(Context& c, const TexImage3dArgs& a, VolumeUpload v) {
  if (reject_inside_begin_end(c)) return;
  bool size_ok = true;
  if (GLenum error = validate(a, size_ok)) return record_error(c, error);
  if (a.target == GL_PROXY_TEXTURE_3D) return set_proxy_level(c, a, size_ok);
  if (v.upload.error) return record_error(c, v.upload.error);
  if (texel_count(a.width, a.height, a.depth) > kMaxTextureTexels)
    return record_error(c, GL_OUT_OF_MEMORY);
  const pipeline::TextureBaseFormat base = *base_format_of(a.internal_format);
  TextureObject& object = bound_texture(c, active_unit(c), TextureBindingTarget::k3d);
  release_image_from_draws(c, object);
  try {
    pipeline::TextureLevel level;
    level.border = a.border;
    level.width = a.width - 2 * a.border;
    level.height = a.height - 2 * a.border;
    level.depth = a.depth - 2 * a.border;
    const auto count = static_cast<size_t>(texel_count(a.width, a.height, a.depth));
    if (!v.upload.null_data) level.texels = volume_texels(c, v, a.height, a.depth);
    if (level.texels.size() == count)
      texels_of_base_format(base, level.texels.data(), count);
    else
      level.texels.assign(count, 0u);  // NULL data (§3.8.1: undefined; zeros here)
    store_level(object, a.level, std::move(level), {a.internal_format, base});
    regenerate_mipmaps(object, a.level);
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

GLenum check_tex_sub_image_3d(const Context& c, const TexSubImage3dArgs& a) {
  if (a.target != GL_TEXTURE_3D) return GL_INVALID_ENUM;
  if (!level_in_range(a.level) || a.width < 0 || a.height < 0 || a.depth < 0)
    return GL_INVALID_VALUE;
  const TextureObject& object = bound_texture(c, active_unit(c), TextureBindingTarget::k3d);
  const auto index = static_cast<size_t>(a.level);
  if (object.image->target != pipeline::TextureTarget::k3d ||
      index >= object.image->levels.size() || object.image->levels[index].width == 0)
    return GL_INVALID_OPERATION;
  const pipeline::TextureLevel& level = object.image->levels[index];
  const int64_t b = level.border;
  auto inside = [b](GLint offset, GLsizei size, int extent) {
    return offset >= -b && int64_t{offset} + size <= extent + b;
  };
  return inside(a.xoffset, a.width, level.width) && inside(a.yoffset, a.height, level.height) &&
                 inside(a.zoffset, a.depth, level.depth)
             ? GLenum{GL_NO_ERROR}
             : GLenum{GL_INVALID_VALUE};
}

namespace {

// Writes width × height × depth texels (image after image) at the offsets.
void write_sub_volume(TextureObject& object, const TexSubImage3dArgs& a,
                      const std::vector<uint32_t>& texels) {
  const auto index = static_cast<size_t>(a.level);
  const pipeline::TextureBaseFormat base = object.level_formats[index].base;
  pipeline::TextureLevel& level = mutable_image(object).levels[index];
  const int b = level.border;
  const auto row = static_cast<size_t>(level.stored_width());
  const size_t image = row * static_cast<size_t>(level.height + 2 * b);
  size_t from = 0;
  for (int k = 0; k < a.depth; ++k)
    for (int j = 0; j < a.height; ++j)
      for (int i = 0; i < a.width; ++i, ++from)
        level.texels[static_cast<size_t>(a.zoffset + b + k) * image +
                     static_cast<size_t>(a.yoffset + b + j) * row +
                     static_cast<size_t>(a.xoffset + b + i)] =
            texel_of_base_format(base, texels[from]);
}

TextureObject* sub_volume_object(Context& c, const TexSubImage3dArgs& a) {
  if (GLenum error = check_tex_sub_image_3d(c, a)) return record_error(c, error), nullptr;
  return &bound_texture(c, active_unit(c), TextureBindingTarget::k3d);
}

}  // namespace

void tex_sub_image_3d(Context& c, const TexSubImage3dArgs& a, const VolumeUpload& v) {
  if (reject_inside_begin_end(c)) return;
  const TexelUpload& u = v.upload;
  if (u.error && u.error != GL_OUT_OF_MEMORY) return record_error(c, u.error);
  TextureObject* object = sub_volume_object(c, a);
  if (!object) return;
  if (u.error) return record_error(c, u.error);
  if (u.null_data || texel_count(a.width, a.height, a.depth) == 0) return;
  release_image_from_draws(c, *object);
  try {
    const std::vector<uint32_t> texels = volume_texels(c, v, a.height, a.depth);
    if (texels.size() != static_cast<size_t>(texel_count(a.width, a.height, a.depth))) return;
    write_sub_volume(*object, a, texels);
    regenerate_mipmaps(*object, a.level);
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

void copy_tex_sub_image_3d(Context& c, const TexSubImage3dArgs& a, GLint x, GLint y) {
  if (reject_inside_begin_end(c)) return;
  TextureObject* object = sub_volume_object(c, a);
  if (!object) return;
  if (c.state.pixel.read_buffer == GL_NONE) return record_error(c, GL_INVALID_OPERATION);
  if (a.width == 0 || a.height == 0) return;
  c.pipeline.finish();
  try {
    const TexelRectangle rectangle =
        read_framebuffer_texels(c.framebuffer, x, y, a.width, a.height, c.state.pixel.transfer);
    write_sub_volume(*object, a, rectangle.rgba);
    regenerate_mipmaps(*object, a.level);
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

namespace {

// Where output texel x of one axis reads the source: texel `first` and,
// when `pair`, the next one too (an interior texel of an axis that halves).
struct AxisTaps {
  int first = 0;
  bool pair = false;
};

AxisTaps axis_taps(int x, int half_size, int source_size, int border) {
  if (x < border) return {0, false};
  if (x >= half_size + border) return {source_size + 2 * border - 1, false};
  const bool halves = source_size > 1;
  return {border + (x - border) * (halves ? 2 : 1), halves};
}

}  // namespace

pipeline::TextureLevel halve_volume_level(const pipeline::TextureLevel& source, bool round) {
  pipeline::TextureLevel half;
  const int b = source.border;
  half.border = b;
  half.width = std::max(1, source.width / 2);
  half.height = std::max(1, source.height / 2);
  half.depth = std::max(1, source.depth / 2);
  const std::array<int, 3> stored{half.width + 2 * b, half.height + 2 * b, half.depth + 2 * b};
  const auto source_row = static_cast<size_t>(source.stored_width());
  const size_t source_image = source_row * static_cast<size_t>(source.height + 2 * b);
  half.texels.resize(static_cast<size_t>(stored[0]) * stored[1] * stored[2]);
  size_t out = 0;
  for (int z = 0; z < stored[2]; ++z) {
    const AxisTaps tz = axis_taps(z, half.depth, source.depth, b);
    for (int y = 0; y < stored[1]; ++y) {
      const AxisTaps ty = axis_taps(y, half.height, source.height, b);
      for (int x = 0; x < stored[0]; ++x, ++out) {
        const AxisTaps tx = axis_taps(x, half.width, source.width, b);
        std::array<uint32_t, 4> sums{};
        uint32_t count = 0;
        for (int dz = 0; dz <= (tz.pair ? 1 : 0); ++dz)
          for (int dy = 0; dy <= (ty.pair ? 1 : 0); ++dy)
            for (int dx = 0; dx <= (tx.pair ? 1 : 0); ++dx, ++count) {
              const uint32_t t = source.texels[static_cast<size_t>(tz.first + dz) * source_image +
                                               static_cast<size_t>(ty.first + dy) * source_row +
                                               static_cast<size_t>(tx.first + dx)];
              for (size_t channel = 0; channel < 4; ++channel)
                sums[channel] += (t >> (8 * channel)) & 0xFFu;
            }
        uint32_t texel = 0;
        for (size_t channel = 0; channel < 4; ++channel)
          texel |= ((sums[channel] + (round ? count / 2 : 0)) / count) << (8 * channel);
        half.texels[out] = texel;
      }
    }
  }
  return half;
}

}  // namespace candela::gl
