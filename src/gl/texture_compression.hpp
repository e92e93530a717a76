// Compressed texture images (ARB_texture_compression, core in GL 1.3;
// OpenGL 1.5 spec §3.8.1 and §3.8.3, §6.1.4) with no specific compressed
// format: GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0, as the spec allows. The
// generic formats (GL_COMPRESSED_RGB …) are accepted by glTexImage* and
// stored uncompressed, so they report their base internal format; every
// glCompressedTex* call names a format that is not supported and fails.
//
// Consumes: the arguments of glCompressedTexImage / SubImage /
//   glGetCompressedTexImage, the bound texture objects.
// Produces: the error each records (the checks, in Mesa's order, compared
//   with it by the texture_cube_state conformance program), and the
//   internal format glGetTexLevelParameter reports.
#pragma once

#include "gl/context.hpp"

namespace candela::gl {

// §3.8.1: an image of a generic compressed format that the GL does not
// compress reports the corresponding base internal format (GL_RGB for
// GL_COMPRESSED_RGB …); any other internal format is reported as given.
GLint reported_internal_format(GLint internal_format);

struct CompressedImageArgs {
  int dimensions = 2;  // 1, 2 or 3
  GLenum target = GL_TEXTURE_2D;
  GLint level = 0;
  GLenum format = 0;  // internalformat (glCompressedTexImage) or format (SubImage)
  GLsizei width = 0, height = 1, depth = 1;
  GLint border = 0;
  GLsizei image_size = 0;
};

// The error of glCompressedTexImage{1,2,3}D (never GL_NO_ERROR: no format
// is supported) and of glCompressedTexSubImage{1,2,3}D.
GLenum compressed_tex_image_error(const Context& context, const CompressedImageArgs& args);
GLenum compressed_tex_sub_image_error(const Context& context, const CompressedImageArgs& args);

// glGetCompressedTexImage's error: no image is compressed.
GLenum get_compressed_tex_image_error(const Context& context, GLenum target, GLint level);

}  // namespace candela::gl
