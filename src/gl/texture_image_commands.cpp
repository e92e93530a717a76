// glTexImage's errors in Mesa's order: inside glBegin, target
// (GL_INVALID_ENUM), level, border, negative size (GL_INVALID_VALUE),
// internal format (GL_INVALID_VALUE), format and type, then the size
// limits (GL_INVALID_VALUE; a proxy records none and reads back zeros).
// Non-power-of-two sizes are accepted (GL 2.0, as Mesa). A change to an
// image first lets the pipeline finish the draws holding it, and copies it
// if one still does (texture_objects.hpp).
#include "gl/texture_image_commands.hpp"

#include <algorithm>
#include <memory>
#include <new>

#include "gl/dispatch.hpp"
#include "gl/limits.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/texture_formats.hpp"
#include "gl/texture_image_3d.hpp"
#include "gl/texture_objects.hpp"
#include "gl/texture_upload.hpp"

namespace candela::gl {
namespace {

struct ImageTarget {
  TextureBindingTarget target;
  bool proxy;
  int face = 0;  // a cube map's face (§3.8.6), 0 otherwise
};

std::optional<ImageTarget> image_target(GLenum target, int dimensions) {
  if (dimensions == 1) {
    if (target == GL_TEXTURE_1D) return ImageTarget{TextureBindingTarget::k1d, false};
    if (target == GL_PROXY_TEXTURE_1D) return ImageTarget{TextureBindingTarget::k1d, true};
  } else {
    if (target == GL_TEXTURE_2D) return ImageTarget{TextureBindingTarget::k2d, false};
    if (target == GL_PROXY_TEXTURE_2D) return ImageTarget{TextureBindingTarget::k2d, true};
    if (std::optional<int> face = cube_map_face(target))
      return ImageTarget{TextureBindingTarget::kCubeMap, false, *face};
    if (target == GL_PROXY_TEXTURE_CUBE_MAP)
      return ImageTarget{TextureBindingTarget::kCubeMap, true};
  }
  return std::nullopt;
}

bool level_in_range(GLint level) {
  return level >= 0 && level < kMaxTextureLevels;
}

// The size limit of `level` (§3.8.1: the largest image is
// GL_MAX_TEXTURE_SIZE + 2·border wide, each level half the one before).
bool size_fits(const TexImageArgs& a, bool cube_map) {
  const int largest = cube_map ? kMaxCubeMapTextureSize : kMaxTextureSize;
  const int64_t limit = int64_t{largest >> a.level} + 2 * a.border;
  return a.width <= limit && (a.dimensions == 1 || a.height <= limit);
}

// The copy commands pass format 0: their source is the framebuffer.
GLenum validate_tex_image_args(const TexImageArgs& a, bool& size_ok) {
  size_ok = true;
  const std::optional<ImageTarget> target = image_target(a.target, a.dimensions);
  if (!target) return GL_INVALID_ENUM;
  if (!level_in_range(a.level)) return GL_INVALID_VALUE;
  if (a.border != 0 && a.border != 1) return GL_INVALID_VALUE;
  if (a.width < 0 || a.height < 0) return GL_INVALID_VALUE;
  // §3.8.6: a cube map's images are square.
  const bool cube_map = target->target == TextureBindingTarget::kCubeMap;
  if (cube_map && a.width != a.height) return GL_INVALID_VALUE;
  if (!base_format_of(a.internal_format)) return GL_INVALID_VALUE;
  if (a.format != 0)
    if (GLenum error = validate_texel_format(a.format, a.type)) return error;
  const bool has_border_room =
      a.width >= 2 * a.border && (a.dimensions == 1 || a.height >= 2 * a.border);
  size_ok = has_border_room && size_fits(a, cube_map);
  return size_ok || target->proxy ? GL_NO_ERROR : GLenum{GL_INVALID_VALUE};
}

// One level from RGBA texels of the full stored size (border included).
// The upload's texels are converted in place and become the level's.
pipeline::TextureLevel make_level(const TexImageArgs& a, TexelUpload&& upload,
                                  pipeline::TextureBaseFormat base) {
  pipeline::TextureLevel level;
  level.border = a.border;
  level.width = a.width - 2 * a.border;
  level.height = a.dimensions == 1 ? 1 : a.height - 2 * a.border;
  const size_t count = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
  if (upload.null_data || upload.texels.rgba.size() != count) {
    level.texels.assign(count, 0u);
    return level;
  }
  level.texels = std::move(upload.texels.rgba);
  texels_of_base_format(base, level.texels.data(), level.texels.size());
  return level;
}

void set_proxy_level(Context& c, const TexImageArgs& a, bool size_ok) {
  ProxyTexture& proxy = a.dimensions == 1                       ? c.textures.proxy_1d
                        : a.target == GL_PROXY_TEXTURE_CUBE_MAP ? c.textures.proxy_cube_map
                                                                : c.textures.proxy_2d;
  const auto index = static_cast<size_t>(a.level);
  if (proxy.levels.size() <= index) proxy.levels.resize(index + 1);
  ProxyTextureLevel& level = proxy.levels[index];
  level = {};
  if (!size_ok) return;  // a proxy too large reads back as all zeros
  level.width = a.width;
  level.height = a.dimensions == 1 ? 1 : a.height;
  level.border = a.border;
  level.format = {a.internal_format, *base_format_of(a.internal_format)};
}

}  // namespace

void tex_image(Context& c, const TexImageArgs& a, TexelUpload upload) {
  if (reject_inside_begin_end(c)) return;
  bool size_ok = true;
  if (GLenum error = validate_tex_image_args(a, size_ok)) return record_error(c, error);
  const ImageTarget target = *image_target(a.target, a.dimensions);
  if (target.proxy) return set_proxy_level(c, a, size_ok);
  if (upload.error) return record_error(c, upload.error);
  if (int64_t{a.width} * a.height > kMaxTextureTexels) return record_error(c, GL_OUT_OF_MEMORY);
  if (upload.untransferred)
    upload.texels = transfer_texels(*upload.untransferred, c.state.pixel.transfer);
  TextureObject& object = bound_texture(c, active_unit(c), target.target);
  const pipeline::TextureBaseFormat base = *base_format_of(a.internal_format);
  release_image_from_draws(c, object);
  try {
    store_level(object, a.level, make_level(a, std::move(upload), base), {a.internal_format, base},
                target.face);
    if (object.parameters.generate_mipmap && a.level == object.parameters.base_level)
      generate_mipmaps(object, target.face);
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

std::optional<int> cube_map_face(GLenum target) {
  if (target < GL_TEXTURE_CUBE_MAP_POSITIVE_X || target > GL_TEXTURE_CUBE_MAP_NEGATIVE_Z)
    return std::nullopt;
  return static_cast<int>(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
}

GLenum validate_tex_image(const TexImageArgs& a) {
  bool size_ok = true;
  return validate_tex_image_args(a, size_ok);
}

void copy_tex_image(Context& c, const TexImageArgs& a, GLint x, GLint y) {
  if (reject_inside_begin_end(c)) return;
  bool size_ok = true;
  if (GLenum error = validate_tex_image_args(a, size_ok)) return record_error(c, error);
  if (image_target(a.target, a.dimensions)->proxy) return record_error(c, GL_INVALID_ENUM);
  if (c.state.pixel.read_buffer == GL_NONE) return record_error(c, GL_INVALID_OPERATION);
  if (int64_t{a.width} * a.height > kMaxTextureTexels) return record_error(c, GL_OUT_OF_MEMORY);
  c.pipeline.finish();
  TexelUpload upload;
  try {
    upload.texels =
        read_framebuffer_texels(c.framebuffer, x, y, a.width, a.height, c.state.pixel.transfer);
  } catch (const std::bad_alloc&) {
    return record_error(c, GL_OUT_OF_MEMORY);
  }
  tex_image(c, a, std::move(upload));
}

GLenum check_tex_sub_image(const Context& c, const TexSubImageArgs& a) {
  const std::optional<ImageTarget> target = image_target(a.target, a.dimensions);
  if (!target || target->proxy) return GL_INVALID_ENUM;
  if (!level_in_range(a.level) || a.width < 0 || a.height < 0) return GL_INVALID_VALUE;
  const TextureObject& object = bound_texture(c, active_unit(c), target->target);
  const std::vector<pipeline::TextureLevel>& levels = object.image->face_levels(target->face);
  const auto index = static_cast<size_t>(a.level);
  if (index >= levels.size() || levels[index].width == 0) return GL_INVALID_OPERATION;
  const pipeline::TextureLevel& level = levels[index];
  const int64_t b = level.border;
  const bool x_ok = a.xoffset >= -b && int64_t{a.xoffset} + a.width <= level.width + b;
  const int64_t rows = a.dimensions == 1 ? 1 : level.height + b;
  const int64_t y_first = a.dimensions == 1 ? 0 : -b;
  const bool y_ok = a.yoffset >= y_first && int64_t{a.yoffset} + a.height <= rows;
  return x_ok && y_ok ? GLenum{GL_NO_ERROR} : GLenum{GL_INVALID_VALUE};
}

namespace {

// The object a sub-image command changes, or nullptr after recording the
// error of check_tex_sub_image.
TextureObject* sub_image_object(Context& c, const TexSubImageArgs& a) {
  if (GLenum error = check_tex_sub_image(c, a)) return record_error(c, error), nullptr;
  return &bound_texture(c, active_unit(c), image_target(a.target, a.dimensions)->target);
}

int face_of(const TexSubImageArgs& a) {
  return image_target(a.target, a.dimensions)->face;
}

void write_sub_image(TextureObject& object, const TexSubImageArgs& a, const TexelRectangle& t) {
  const auto index = static_cast<size_t>(a.level);
  const int face = face_of(a);
  const pipeline::TextureBaseFormat base = object.face_formats(face)[index].base;
  pipeline::TextureLevel& level = mutable_image(object).face_levels(face)[index];
  const int b = level.border;
  const int y_shift = a.dimensions == 1 ? 0 : b;
  const auto stride = static_cast<size_t>(level.stored_width());
  for (int j = 0; j < t.height; ++j)
    for (int i = 0; i < t.width; ++i)
      level.texels[static_cast<size_t>(a.yoffset + y_shift + j) * stride +
                   static_cast<size_t>(a.xoffset + b + i)] =
          texel_of_base_format(base, t.rgba[static_cast<size_t>(j) * size_t(t.width) + size_t(i)]);
}

}  // namespace

void tex_sub_image(Context& c, const TexSubImageArgs& a, const TexelUpload& upload) {
  if (reject_inside_begin_end(c)) return;
  if (upload.error && upload.error != GL_OUT_OF_MEMORY) return record_error(c, upload.error);
  TextureObject* object = sub_image_object(c, a);
  if (!object) return;
  if (upload.error) return record_error(c, upload.error);
  if (upload.null_data || a.width == 0 || a.height == 0) return;
  release_image_from_draws(c, *object);
  try {
    if (upload.untransferred)
      write_sub_image(*object, a, transfer_texels(*upload.untransferred, c.state.pixel.transfer));
    else
      write_sub_image(*object, a, upload.texels);
    if (object->parameters.generate_mipmap && a.level == object->parameters.base_level)
      generate_mipmaps(*object, face_of(a));
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

void copy_tex_sub_image(Context& c, const TexSubImageArgs& a, GLint x, GLint y) {
  if (reject_inside_begin_end(c)) return;
  TextureObject* object = sub_image_object(c, a);
  if (!object) return;
  if (c.state.pixel.read_buffer == GL_NONE) return record_error(c, GL_INVALID_OPERATION);
  if (a.width == 0 || a.height == 0) return;
  c.pipeline.finish();
  try {
    write_sub_image(
        *object, a,
        read_framebuffer_texels(c.framebuffer, x, y, a.width, a.height, c.state.pixel.transfer));
    if (object->parameters.generate_mipmap && a.level == object->parameters.base_level)
      generate_mipmaps(*object, face_of(a));
  } catch (const std::bad_alloc&) {
    record_error(c, GL_OUT_OF_MEMORY);
  }
}

void generate_mipmaps(TextureObject& object, int face) {
  const auto base = static_cast<size_t>(object.parameters.base_level);
  if (base >= object.image->face_levels(face).size()) return;
  const TextureLevelFormat format = object.face_formats(face)[base];
  for (size_t level = base; level + 1 < static_cast<size_t>(kMaxTextureLevels); ++level) {
    const pipeline::TextureLevel& source = object.image->face_levels(face)[level];
    // An empty level (a width or height of 0) has nothing to halve.
    if (source.width <= 0 || source.height <= 0 || source.texels.empty()) break;
    if (source.width <= 1 && source.height <= 1 && source.depth <= 1) break;
    if (static_cast<int>(level) >= object.parameters.max_level) break;
    pipeline::TextureLevel half = object.image->target == pipeline::TextureTarget::k3d
                                      ? halve_volume_level(source)
                                      : halve_texture_level(source, object.image->target);
    store_level(object, static_cast<int>(level) + 1, std::move(half), format, face);
  }
}

}  // namespace candela::gl

namespace candela::gl {

pipeline::TextureLevel halve_texture_level(const pipeline::TextureLevel& source,
                                           pipeline::TextureTarget target) {
  pipeline::TextureLevel half;
  const bool one_d = target == pipeline::TextureTarget::k1d;
  half.border = source.border;
  half.width = std::max(1, source.width / 2);
  half.height = one_d ? 1 : std::max(1, source.height / 2);
  const int b = source.border;
  const int rows = one_d ? 1 : half.height + 2 * b;
  const int source_rows = one_d ? 1 : source.height + 2 * b;
  const int row_border = one_d ? 0 : b;
  const auto stride = static_cast<size_t>(half.stored_width());
  const auto source_stride = static_cast<size_t>(source.stored_width());
  half.texels.assign(stride * static_cast<size_t>(rows), 0u);
  auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, source.stored_width() - 1);
    y = std::clamp(y, 0, source_rows - 1);
    return source.texels[static_cast<size_t>(y) * source_stride + static_cast<size_t>(x)];
  };
  const int step_x = source.width > 1 ? 2 : 1;
  const int step_y = !one_d && source.height > 1 ? 2 : 1;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < half.stored_width(); ++x) {
      // Interior texel (x − b, y − b) covers source texels from 2(x − b);
      // border texels take the source's border at the matching place.
      const int sx =
          x < b ? 0 : (x >= half.width + b ? source.stored_width() - 1 : b + (x - b) * step_x);
      const int sy = y < row_border
                         ? 0
                         : (y >= half.height + row_border ? source_rows - 1
                                                          : row_border + (y - row_border) * step_y);
      const bool interior_x = x >= b && x < half.width + b;
      const bool interior_y = one_d || (y >= row_border && y < half.height + row_border);
      const int dx = interior_x && step_x == 2 ? 1 : 0, dy = interior_y && step_y == 2 ? 1 : 0;
      const uint32_t t[4] = {texel(sx, sy), texel(sx + dx, sy), texel(sx, sy + dy),
                             texel(sx + dx, sy + dy)};
      uint32_t out = 0;
      for (int shift = 0; shift < 32; shift += 8) {
        uint32_t sum = 0;
        for (uint32_t v : t) sum += (v >> shift) & 0xFFu;
        out |= ((sum + 2) / 4) << shift;
      }
      half.texels[static_cast<size_t>(y) * stride + static_cast<size_t>(x)] = out;
    }
  return half;
}

}  // namespace candela::gl
