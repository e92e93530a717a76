// The compressed texture entry points (OpenGL 1.5 spec §3.8.3, §6.1.4):
// glCompressedTexImage{1,2,3}D, glCompressedTexSubImage{1,2,3}D and
// glGetCompressedTexImage. Candela supports no specific compressed format
// (texture_compression.hpp), so each records its error and reads no data.
// The image commands are compiled into a display list (§5.4; the error is
// recorded when the list runs), except on a proxy target; the query never.
#include "gl/dispatch.hpp"
#include "gl/texture_compression.hpp"

namespace candela::gl {
namespace {

bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D ||
         target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_CUBE_MAP;
}

void submit_compressed_image(const CompressedImageArgs& args) {
  auto command = [=](Context& c) {
    if (GLenum error = compressed_tex_image_error(c, args)) record_error(c, error);
  };
  if (is_proxy(args.target)) return with_context(command);
  submit(command);
}

void submit_compressed_sub_image(const CompressedImageArgs& args) {
  submit([=](Context& c) {
    if (GLenum error = compressed_tex_sub_image_error(c, args)) record_error(c, error);
  });
}

}  // namespace
}  // namespace candela::gl

using namespace candela::gl;

extern "C" {

void glCompressedTexImage1D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                            GLint border, GLsizei imageSize, const GLvoid*) {
  submit_compressed_image({1, target, level, internalformat, width, 1, 1, border, imageSize});
}
void glCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                            GLsizei height, GLint border, GLsizei imageSize, const GLvoid*) {
  submit_compressed_image({2, target, level, internalformat, width, height, 1, border, imageSize});
}
void glCompressedTexImage3D(GLenum target, GLint level, GLenum internalformat, GLsizei width,
                            GLsizei height, GLsizei depth, GLint border, GLsizei imageSize,
                            const GLvoid*) {
  submit_compressed_image(
      {3, target, level, internalformat, width, height, depth, border, imageSize});
}
void glCompressedTexSubImage1D(GLenum target, GLint level, GLint, GLsizei width, GLenum format,
                               GLsizei imageSize, const GLvoid*) {
  submit_compressed_sub_image({1, target, level, format, width, 1, 1, 0, imageSize});
}
void glCompressedTexSubImage2D(GLenum target, GLint level, GLint, GLint, GLsizei width,
                               GLsizei height, GLenum format, GLsizei imageSize, const GLvoid*) {
  submit_compressed_sub_image({2, target, level, format, width, height, 1, 0, imageSize});
}
void glCompressedTexSubImage3D(GLenum target, GLint level, GLint, GLint, GLint, GLsizei width,
                               GLsizei height, GLsizei depth, GLenum format, GLsizei imageSize,
                               const GLvoid*) {
  submit_compressed_sub_image({3, target, level, format, width, height, depth, 0, imageSize});
}
void glGetCompressedTexImage(GLenum target, GLint level, GLvoid*) {
  with_context([=](Context& c) {
    if (GLenum error = get_compressed_tex_image_error(c, target, level)) record_error(c, error);
  });
}

}  // extern "C"
