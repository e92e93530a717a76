// The 3D texture entry points (OpenGL 1.5 spec §3.8.1–3.8.2, GL 1.2;
// EXT_texture3D): glTexImage3D, glTexSubImage3D, glCopyTexSubImage3D (their
// work in texture_image_3d.cpp), their EXT_texture3D / EXT_copy_texture
// names, and the EXT_copy_texture names of the 1D and 2D copies. The client
// image is unpacked when the command is issued, with that moment's unpack
// modes; a display list holds the texels and applies the pixel transfer of
// each execution (§5.4). A proxy glTexImage3D runs at once, never compiled.
#include <memory>

#include "gl/dispatch.hpp"
#include "gl/texture_image_3d.hpp"

namespace candela::gl {
namespace {

// The pixel transfer of a command executed at once; nullptr while compiling.
const PixelTransferState* transfer_now(const Context& c) {
  return c.lists.is_compiling() ? nullptr : &c.state.pixel.transfer;
}

void submit_tex_image_3d(const TexImage3dArgs& args, const void* pixels) {
  Context* context = entry_context();
  if (!context) return;
  if (args.target == GL_PROXY_TEXTURE_3D) return tex_image_3d(*context, args, VolumeUpload{});
  VolumeUpload volume;
  volume.upload.error = validate_tex_image_3d(args);
  if (!volume.upload.error)
    volume = unpack_volume(args.width, args.height, args.depth, args.format, args.type,
                           context->client.pixel_store.unpack, pixels, transfer_now(*context));
  if (!context->lists.is_compiling()) return tex_image_3d(*context, args, std::move(volume));
  auto upload = std::make_shared<const VolumeUpload>(std::move(volume));
  submit([=](Context& c) { tex_image_3d(c, args, *upload); });
}

void submit_tex_sub_image_3d(const TexSubImage3dArgs& args, GLenum format, GLenum type,
                             const void* pixels) {
  Context* context = entry_context();
  if (!context) return;
  auto volume = std::make_shared<VolumeUpload>();
  volume->upload.error = validate_texel_format(format, type);
  // Executed at once, a call that will fail reads no client memory.
  if (!volume->upload.error && !context->lists.is_compiling())
    volume->upload.error = check_tex_sub_image_3d(*context, args);
  if (!volume->upload.error && args.width >= 0 && args.height >= 0 && args.depth >= 0)
    *volume = unpack_volume(args.width, args.height, args.depth, format, type,
                            context->client.pixel_store.unpack, pixels, transfer_now(*context));
  submit([=](Context& c) { tex_sub_image_3d(c, args, *volume); });
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glTexImage3D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height,
                  GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  submit_tex_image_3d({target, level, internalformat, width, height, depth, border, format, type},
                      pixels);
}
void glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                     GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                     const GLvoid* pixels) {
  submit_tex_sub_image_3d({target, level, xoffset, yoffset, zoffset, width, height, depth}, format,
                          type, pixels);
}
void glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                         GLint x, GLint y, GLsizei width, GLsizei height) {
  const TexSubImage3dArgs args{target, level, xoffset, yoffset, zoffset, width, height, 1};
  submit([=](Context& c) { copy_tex_sub_image_3d(c, args, x, y); });
}

// GL_EXT_texture3D
GLAPI void GLAPIENTRY glTexImage3DEXT(GLenum target, GLint level, GLenum internalformat,
                                      GLsizei width, GLsizei height, GLsizei depth, GLint border,
                                      GLenum format, GLenum type, const void* pixels) {
  glTexImage3D(target, level, static_cast<GLint>(internalformat), width, height, depth, border,
               format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                         GLint zoffset, GLsizei width, GLsizei height,
                                         GLsizei depth, GLenum format, GLenum type,
                                         const void* pixels) {
  glTexSubImage3D(target, level, xoffset, yoffset, zoffset, width, height, depth, format, type,
                  pixels);
}

// GL_EXT_copy_texture
GLAPI void GLAPIENTRY glCopyTexSubImage3DEXT(GLenum target, GLint level, GLint xoffset,
                                             GLint yoffset, GLint zoffset, GLint x, GLint y,
                                             GLsizei width, GLsizei height) {
  glCopyTexSubImage3D(target, level, xoffset, yoffset, zoffset, x, y, width, height);
}
GLAPI void GLAPIENTRY glCopyTexImage1DEXT(GLenum target, GLint level, GLenum internalformat,
                                          GLint x, GLint y, GLsizei width, GLint border) {
  glCopyTexImage1D(target, level, internalformat, x, y, width, border);
}
GLAPI void GLAPIENTRY glCopyTexImage2DEXT(GLenum target, GLint level, GLenum internalformat,
                                          GLint x, GLint y, GLsizei width, GLsizei height,
                                          GLint border) {
  glCopyTexImage2D(target, level, internalformat, x, y, width, height, border);
}
GLAPI void GLAPIENTRY glCopyTexSubImage1DEXT(GLenum target, GLint level, GLint xoffset, GLint x,
                                             GLint y, GLsizei width) {
  glCopyTexSubImage1D(target, level, xoffset, x, y, width);
}
GLAPI void GLAPIENTRY glCopyTexSubImage2DEXT(GLenum target, GLint level, GLint xoffset,
                                             GLint yoffset, GLint x, GLint y, GLsizei width,
                                             GLsizei height) {
  glCopyTexSubImage2D(target, level, xoffset, yoffset, x, y, width, height);
}

}  // extern "C"
