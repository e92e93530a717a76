// The order of the checks is Mesa's (the spec names the errors, not their
// order): inside glBegin (GL_INVALID_OPERATION), the target
// (GL_INVALID_ENUM), then for glCompressedTexImage the format
// (GL_INVALID_ENUM: §3.8.3, not a specific compressed format, which here
// is every format), for glCompressedTexSubImage2D the image, which is
// never compressed (GL_INVALID_OPERATION), for glGetCompressedTexImage the
// level, then the image.
#include "gl/texture_compression.hpp"

#include "gl/limits.hpp"
#include "gl/texture_image_commands.hpp"
#include "gl/texture_objects.hpp"
#include "gl/texture_upload.hpp"

namespace candela::gl {
namespace {

// The targets of glCompressedTexImage / SubImage of each dimension
// (§3.8.3: those of glTexImage; the proxies only for the image command).
bool compressed_target(int dimensions, GLenum target, bool proxies) {
  switch (dimensions) {
    case 1:
      return target == GL_TEXTURE_1D || (proxies && target == GL_PROXY_TEXTURE_1D);
    case 2:
      return target == GL_TEXTURE_2D || cube_map_face(target).has_value() ||
             (proxies && (target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP));
    default:
      return target == GL_TEXTURE_3D || (proxies && target == GL_PROXY_TEXTURE_3D);
  }
}

// The specific compressed formats Candela supports: none (§3.8.1 allows
// GL_NUM_COMPRESSED_TEXTURE_FORMATS = 0). The generic ones are not
// specific, so they fail here too, as §3.8.3 requires.
bool is_supported_compressed_format(GLenum) {
  return false;
}

}  // namespace

GLint reported_internal_format(GLint internal_format) {
  switch (internal_format) {
    case GL_COMPRESSED_ALPHA:
      return GL_ALPHA;
    case GL_COMPRESSED_LUMINANCE:
      return GL_LUMINANCE;
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      return GL_LUMINANCE_ALPHA;
    case GL_COMPRESSED_INTENSITY:
      return GL_INTENSITY;
    case GL_COMPRESSED_RGB:
      return GL_RGB;
    case GL_COMPRESSED_RGBA:
      return GL_RGBA;
    default:
      return internal_format;
  }
}

GLenum compressed_tex_image_error(const Context& c, const CompressedImageArgs& a) {
  if (c.begin_end.active) return GL_INVALID_OPERATION;
  if (!compressed_target(a.dimensions, a.target, true)) return GL_INVALID_ENUM;
  if (!is_supported_compressed_format(a.format)) return GL_INVALID_ENUM;
  return GL_INVALID_OPERATION;  // unreachable while no format is supported
}

GLenum compressed_tex_sub_image_error(const Context& c, const CompressedImageArgs& a) {
  if (c.begin_end.active) return GL_INVALID_OPERATION;
  if (!compressed_target(a.dimensions, a.target, false)) return GL_INVALID_ENUM;
  // 1D and 3D: no format compresses such images (Mesa has none for 1D; 3D
  // textures have no images yet), so the format decides, as for
  // glCompressedTexImage (GL_INVALID_ENUM).
  if (a.dimensions != 2 && !is_supported_compressed_format(a.format)) return GL_INVALID_ENUM;
  // §3.8.3: `format` must match the image's internal format, and no image
  // has a compressed one: GL_INVALID_OPERATION for any format, an unknown
  // enum included, before the level is looked at (Mesa's order).
  return GL_INVALID_OPERATION;
}

GLenum get_compressed_tex_image_error(const Context& c, GLenum target, GLint level) {
  if (c.begin_end.active) return GL_INVALID_OPERATION;
  if (!compressed_target(1, target, false) && !compressed_target(2, target, false) &&
      !compressed_target(3, target, false))
    return GL_INVALID_ENUM;
  if (level < 0 || level >= kMaxTextureLevels) return GL_INVALID_VALUE;
  // Mesa's answer for a level never specified; a specified one is not
  // compressed (§6.1.4: GL_INVALID_OPERATION).
  if (target == GL_TEXTURE_3D) return GL_INVALID_VALUE;  // no 3D images (yet)
  const std::optional<int> face = cube_map_face(target);
  const TextureObject& object = bound_texture(
      c, active_unit(c), face ? TextureBindingTarget::kCubeMap : *binding_target(target));
  const std::vector<pipeline::TextureLevel>& levels = object.image->face_levels(face.value_or(0));
  const auto index = static_cast<size_t>(level);
  if (index >= levels.size() || levels[index].width == 0) return GL_INVALID_VALUE;
  return GL_INVALID_OPERATION;
}

}  // namespace candela::gl
