// The work of the 3D texture image commands (OpenGL 1.5 spec §3.8.1–3.8.2,
// GL 1.2; EXT_texture3D): glTexImage3D (with GL_PROXY_TEXTURE_3D),
// glTexSubImage3D and glCopyTexSubImage3D, and the 2 × 2 × 2 box filter
// GL_GENERATE_MIPMAP and gluBuild3DMipmaps halve 3D levels with. The entry
// points (api_texture_3d.cpp) unpack the client's images when the command
// is issued, as the 2D ones do (texture_image_commands.hpp).
//
// Consumes: the arguments, the unpacked images (unpack_volume below), the
// bound GL_TEXTURE_3D object.
// Produces: the object's new 3D levels (copy on write), or the proxy's.
//
// A 3D image in client memory is `depth` 2D images, each `height` rows
// (§3.6.4, table 3.5: image k starts GL_UNPACK_IMAGE_HEIGHT rows — height
// when 0 — after image k − 1, GL_UNPACK_SKIP_IMAGES images in). So it is
// unpacked as one 2D image of (depth − 1) · image_height + height rows,
// the first skip_images · image_height rows skipped, and image k's rows
// are rows k · image_height … of it (gather_volume).
#pragma once

#include "gl/context.hpp"
#include "gl/texture_upload.hpp"

namespace candela::gl {

// Levels 0 … kMax3dTextureLevels − 1 of a 3D texture (log2
// GL_MAX_3D_TEXTURE_SIZE + 1, as llvmpipe's 12).
inline constexpr int kMax3dTextureLevels = 12;

struct TexImage3dArgs {
  GLenum target = GL_TEXTURE_3D;
  GLint level = 0;
  GLint internal_format = GL_RGBA;
  GLsizei width = 0, height = 0, depth = 0;  // the border included
  GLint border = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
};

struct TexSubImage3dArgs {
  GLenum target = GL_TEXTURE_3D;
  GLint level = 0;
  GLint xoffset = 0, yoffset = 0, zoffset = 0;
  GLsizei width = 0, height = 0, depth = 0;
};

// Client texels of a 3D image: `upload` holds width × rows texels, image k
// starting at row k · image_rows.
struct VolumeUpload {
  TexelUpload upload;
  int image_rows = 0;
};

// The checks of glTexImage3D that need no context (the error, or
// GL_NO_ERROR; a proxy too large is no error).
GLenum validate_tex_image_3d(const TexImage3dArgs& args);

// glTexSubImage3D's and glCopyTexSubImage3D's checks against the bound level.
GLenum check_tex_sub_image_3d(const Context& context, const TexSubImage3dArgs& args);

// Unpacks a width × height × depth image (format and type validated) with
// `modes`' image height and skipped images; `transfer` as unpack_texels.
VolumeUpload unpack_volume(int width, int height, int depth, GLenum format, GLenum type,
                           const PixelStoreModes& modes, const void* pixels,
                           const PixelTransferState* transfer);

// The width × height × depth texels of an unpacked volume (`rows`: its
// width × rows image, image k from row k · image_rows).
std::vector<uint32_t> gather_volume(const TexelRectangle& rows, int height, int depth,
                                    int image_rows);

void tex_image_3d(Context& context, const TexImage3dArgs& args, VolumeUpload upload);
void tex_sub_image_3d(Context& context, const TexSubImage3dArgs& args, const VolumeUpload& upload);
// `args.depth` is 1: one framebuffer rectangle into image zoffset.
void copy_tex_sub_image_3d(Context& context, const TexSubImage3dArgs& args, GLint x, GLint y);

// One box-filter halving of a 3D level: each texel the rounded mean of the
// 2 × 2 × 2 texels it covers (a dimension of 1 stays 1 and is not
// averaged); border texels come from the source's border at the matching
// place. `round`: the mean rounded to nearest (GL_GENERATE_MIPMAP), else
// truncated (SGI's GLU halves 3D images so, after its 16-bit scaling).
pipeline::TextureLevel halve_volume_level(const pipeline::TextureLevel& source, bool round = true);

}  // namespace candela::gl
