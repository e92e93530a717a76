// The texture image entry points (OpenGL 1.5 spec §3.8.1–3.8.2, §6.1.4):
// glTexImage*, glTexSubImage*, glCopyTexImage*, glCopyTexSubImage* (their
// work in texture_image_commands.cpp), glGetTexImage and
// glGetTexLevelParameter. A proxy glTexImage runs at once, never compiled
// into a display list (§5.4); the queries are never compiled either.
#include <memory>
#include <vector>

#include "gl/dispatch.hpp"
#include "gl/pixel_transfer.hpp"
#include "gl/texture_compression.hpp"
#include "gl/texture_formats.hpp"
#include "gl/texture_image_3d.hpp"
#include "gl/texture_image_commands.hpp"
#include "gl/texture_objects.hpp"

namespace candela::gl {
namespace {

bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D ||
         target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_CUBE_MAP;
}

// A target with images of its own: 1D, 2D or a cube map's face (§3.8.6),
// with the binding it changes and the face.
struct ImageOf {
  TextureBindingTarget binding;
  int face = 0;
};
std::optional<ImageOf> pixels_target(GLenum target) {
  if (target == GL_TEXTURE_1D) return ImageOf{TextureBindingTarget::k1d};
  if (target == GL_TEXTURE_2D) return ImageOf{TextureBindingTarget::k2d};
  if (std::optional<int> face = cube_map_face(target))
    return ImageOf{TextureBindingTarget::kCubeMap, *face};
  return std::nullopt;
}

// Executed at once, a glTexImage that replaces a level of the same size
// unpacks into that level's texels (no fresh allocation, whose page faults
// dominate a large upload). The level is left unspecified meanwhile, so a
// failure (GL_OUT_OF_MEMORY) leaves no inconsistent level behind.
std::vector<uint32_t> take_level_storage(Context& c, const TexImageArgs& args) {
  const std::optional<ImageOf> target = pixels_target(args.target);
  if (c.begin_end.active || c.lists.is_compiling() || !target) return {};
  TextureObject& object = bound_texture(c, active_unit(c), target->binding);
  release_image_from_draws(c, object);
  std::vector<pipeline::TextureLevel>& levels = object.image->face_levels(target->face);
  const auto index = static_cast<size_t>(args.level);
  if (object.image.use_count() != 1 || index >= levels.size()) return {};
  pipeline::TextureLevel& level = levels[index];
  if (level.texels.size() != static_cast<size_t>(args.width) * static_cast<size_t>(args.height))
    return {};
  level.width = level.height = 0;
  return std::move(level.texels);
}

// The pixel transfer of a command executed at once, applied when it is
// issued; nullptr while compiling a list, whose commands apply the state
// of their execution (§5.4).
const PixelTransferState* transfer_now(const Context& c) {
  return c.lists.is_compiling() ? nullptr : &c.state.pixel.transfer;
}

void submit_tex_image(const TexImageArgs& args, const void* pixels) {
  Context* context = entry_context();
  if (!context) return;
  if (is_proxy(args.target)) return tex_image(*context, args, TexelUpload{});
  TexelUpload texels;
  texels.error = validate_tex_image(args);
  if (!texels.error)
    texels = unpack_texels(args.width, args.height, args.format, args.type,
                           context->client.pixel_store.unpack, pixels, transfer_now(*context),
                           pixels ? take_level_storage(*context, args) : std::vector<uint32_t>{});
  // Executed at once, the texels move into the level (no copy).
  if (!context->lists.is_compiling()) return tex_image(*context, args, std::move(texels));
  auto upload = std::make_shared<const TexelUpload>(std::move(texels));
  submit([=](Context& c) { tex_image(c, args, *upload); });
}

void submit_tex_sub_image(const TexSubImageArgs& args, GLenum format, GLenum type,
                          const void* pixels) {
  Context* context = entry_context();
  if (!context) return;
  auto upload = std::make_shared<TexelUpload>();
  upload->error = validate_texel_format(format, type);
  // Executed at once, a call that will fail reads no client memory (the
  // pointer may not hold the rectangle it names); a list records the call
  // and checks it when it runs.
  if (!upload->error && !context->lists.is_compiling())
    upload->error = check_tex_sub_image(*context, args);
  if (!upload->error && args.width >= 0 && args.height >= 0)
    *upload = unpack_texels(args.width, args.height, format, type,
                            context->client.pixel_store.unpack, pixels, transfer_now(*context));
  submit([=](Context& c) { tex_sub_image(c, args, *upload); });
}

// The level glGetTexImage / glGetTexLevelParameter read, or nullptr.
const pipeline::TextureLevel* query_level(const TextureObject& object, int face, GLint level) {
  const std::vector<pipeline::TextureLevel>& levels = object.image->face_levels(face);
  const auto index = static_cast<size_t>(level);
  if (index >= levels.size() || levels[index].width == 0) return nullptr;
  return &levels[index];
}

void get_tex_image(Context& c, GLenum target, GLint level, GLenum format, GLenum type,
                   void* pixels) {
  if (reject_inside_begin_end(c)) return;
  const std::optional<ImageOf> which =
      target == GL_TEXTURE_3D ? ImageOf{TextureBindingTarget::k3d} : pixels_target(target);
  if (!which) return record_error(c, GL_INVALID_ENUM);
  const int levels = target == GL_TEXTURE_3D ? kMax3dTextureLevels : kMaxTextureLevels;
  if (level < 0 || level >= levels) return record_error(c, GL_INVALID_VALUE);
  if (GLenum error = validate_texel_format(format, type)) return record_error(c, error);
  const TextureObject& object = bound_texture(c, active_unit(c), which->binding);
  const pipeline::TextureLevel* l = query_level(object, which->face, level);
  if (!l || !pixels) return;
  // Pack through glReadPixels' packer: the level as an RGBA8 framebuffer.
  const pipeline::TextureBaseFormat base =
      object.face_formats(which->face)[static_cast<size_t>(level)].base;
  // A 3D level packs image after image, each GL_PACK_IMAGE_HEIGHT rows
  // (its height when 0) after the last, GL_PACK_SKIP_IMAGES in (§3.6.4).
  const bool volume = target == GL_TEXTURE_3D;
  const int images = volume ? l->depth + 2 * l->border : 1;
  const int rows = static_cast<int>(l->texels.size()) / l->stored_width() / images;
  std::vector<uint32_t> rgba(l->texels.size());
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = texel_for_readback(base, l->texels[i]);
  const PixelStoreModes& pack = c.client.pixel_store.pack;
  const int64_t image_rows = pack.image_height > 0 ? pack.image_height : rows;
  for (int k = 0; k < images; ++k) {
    PixelStoreModes modes = pack;
    const int64_t skip_rows = pack.skip_rows + (int64_t{pack.skip_images} + k) * image_rows;
    if (volume && skip_rows > INT32_MAX) return record_error(c, GL_INVALID_VALUE);
    if (volume) modes.skip_rows = static_cast<GLint>(skip_rows);
    pipeline::Framebuffer source;
    source.color = {rgba.data() + static_cast<size_t>(k) * static_cast<size_t>(rows) *
                                      static_cast<size_t>(l->stored_width()),
                    l->stored_width(),
                    rows,
                    0,
                    true,
                    pipeline::ColorFormat::kRgba8};
    pack_pixels(source, {0, 0, l->stored_width(), rows, format, type}, modes, pixels);
  }
}

// GL_TEXTURE_COMPRESSED_IMAGE_SIZE's answer for every image: none is
// compressed (Candela supports no specific compressed format).
constexpr double kNotCompressed = -2;

// One value of glGetTexLevelParameter, or nothing for an unknown pname.
// `depth`: the 3D level's depth with its border; 1 for 1D and 2D levels.
std::optional<double> level_parameter(int width, int height, int depth, int border,
                                      TextureLevelFormat format, GLenum pname) {
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      return width;
    case GL_TEXTURE_HEIGHT:
      return height;
    case GL_TEXTURE_DEPTH:
      return width > 0 ? depth : 0;
    case GL_TEXTURE_BORDER:
      return border;
    case GL_TEXTURE_INTERNAL_FORMAT:  // == GL_TEXTURE_COMPONENTS
      // An unspecified level reports GL_RGBA, as Mesa and GL 3 (GL 1.x: 1).
      return format.internal_format != 0 ? reported_internal_format(format.internal_format)
                                         : GL_RGBA;
    case GL_TEXTURE_COMPRESSED:
      return 0;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:
      return kNotCompressed;
    default:
      if (format.internal_format == 0)
        return texture_component_size(pipeline::TextureBaseFormat::kRgba, pname) ? 0 : -1;
      if (std::optional<int> size = texture_component_size(format.base, pname)) return *size;
      return std::nullopt;
  }
}

std::optional<double> get_level_parameter(Context& c, GLenum target, GLint level, GLenum pname) {
  if (reject_inside_begin_end(c)) return std::nullopt;
  const bool proxy = is_proxy(target);
  const bool volume = target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D;
  const std::optional<ImageOf> which =
      target == GL_TEXTURE_3D ? ImageOf{TextureBindingTarget::k3d} : pixels_target(target);
  if (!proxy && !which) return record_error(c, GL_INVALID_ENUM), std::nullopt;
  if (level < 0 || level >= (volume ? kMax3dTextureLevels : kMaxTextureLevels))
    return record_error(c, GL_INVALID_VALUE), std::nullopt;
  std::optional<double> value;
  if (proxy) {
    const ProxyTexture& p = target == GL_PROXY_TEXTURE_1D   ? c.textures.proxy_1d
                            : target == GL_PROXY_TEXTURE_2D ? c.textures.proxy_2d
                            : target == GL_PROXY_TEXTURE_3D ? c.textures.proxy_3d
                                                            : c.textures.proxy_cube_map;
    ProxyTextureLevel l;
    if (static_cast<size_t>(level) < p.levels.size()) l = p.levels[static_cast<size_t>(level)];
    value = level_parameter(l.width, l.height, volume ? l.depth : 1, l.border, l.format, pname);
  } else {
    const TextureObject& object = bound_texture(c, active_unit(c), which->binding);
    const pipeline::TextureLevel* l = query_level(object, which->face, level);
    const bool one_d = target == GL_TEXTURE_1D;
    const int depth = l && volume ? l->depth + 2 * l->border : 1;
    // A level specified empty (a size of 0) keeps its format, as Mesa.
    const auto index = static_cast<size_t>(level);
    const std::vector<TextureLevelFormat>& formats = object.face_formats(which->face);
    const TextureLevelFormat format =
        index < formats.size() ? formats[index] : TextureLevelFormat{};
    value = l ? level_parameter(l->stored_width(), one_d ? 1 : l->height + 2 * l->border, depth,
                                l->border, format, pname)
              : level_parameter(0, 0, 0, 0, format, pname);
  }
  // §6.1.3: the compressed size of an image that is not compressed.
  if (value == kNotCompressed) return record_error(c, GL_INVALID_OPERATION), std::nullopt;
  if (!value || *value < 0) return record_error(c, GL_INVALID_ENUM), std::nullopt;
  return value;
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLint border,
                  GLenum format, GLenum type, const GLvoid* pixels) {
  submit_tex_image({1, target, level, internalformat, width, 1, border, format, type}, pixels);
}
void glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  submit_tex_image({2, target, level, internalformat, width, height, border, format, type}, pixels);
}
void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                     GLenum type, const GLvoid* pixels) {
  submit_tex_sub_image({1, target, level, xoffset, 0, width, 1}, format, type, pixels);
}
void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                     GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  submit_tex_sub_image({2, target, level, xoffset, yoffset, width, height}, format, type, pixels);
}
void glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLint border) {
  const TexImageArgs args{1, target, level, GLint(internalformat), width, 1, border, 0, 0};
  submit([=](Context& c) { copy_tex_image(c, args, x, y); });
}
void glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x, GLint y,
                      GLsizei width, GLsizei height, GLint border) {
  const TexImageArgs args{2, target, level, GLint(internalformat), width, height, border, 0, 0};
  submit([=](Context& c) { copy_tex_image(c, args, x, y); });
}
void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                         GLsizei width) {
  const TexSubImageArgs args{1, target, level, xoffset, 0, width, 1};
  submit([=](Context& c) { copy_tex_sub_image(c, args, x, y); });
}
void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                         GLsizei width, GLsizei height) {
  const TexSubImageArgs args{2, target, level, xoffset, yoffset, width, height};
  submit([=](Context& c) { copy_tex_sub_image(c, args, x, y); });
}

void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  with_context([=](Context& c) { get_tex_image(c, target, level, format, type, pixels); });
}
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  with_context([=](Context& c) {
    if (std::optional<double> v = get_level_parameter(c, target, level, pname); v && params)
      *params = static_cast<GLint>(*v);
  });
}
void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  with_context([=](Context& c) {
    if (std::optional<double> v = get_level_parameter(c, target, level, pname); v && params)
      *params = static_cast<GLfloat>(*v);
  });
}

}  // extern "C"
