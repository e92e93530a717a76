// The work of the texture image commands (OpenGL 1.5 spec §3.8.1–3.8.2):
// glTexImage1D/2D (proxies included; 2D also on the six faces of a cube
// map, §3.8.6), glTexSubImage1D/2D,
// glCopyTexImage1D/2D, glCopyTexSubImage1D/2D, and GL_GENERATE_MIPMAP
// (GL 1.4 §3.8.8). The entry points (api_texture_image.cpp) unpack client
// images when the command is issued, with that moment's unpack modes, so
// a display list holds the texels (§5.4); these functions run the command
// and record its errors.
//
// Consumes: the arguments, the unpacked texels (texture_upload.hpp), the
// bound texture object.
// Produces: the object's new levels (copy on write, texture_objects.hpp),
// or the proxy's level sizes.
#pragma once

#include <optional>

#include "gl/context.hpp"
#include "gl/texture_upload.hpp"

namespace candela::gl {

struct TexImageArgs {
  int dimensions = 2;  // 1 or 2
  GLenum target = GL_TEXTURE_2D;
  GLint level = 0;
  GLint internal_format = GL_RGBA;
  GLsizei width = 0, height = 1;  // the border included; height 1 for 1D
  GLint border = 0;
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;  // format 0: a copy
};

struct TexSubImageArgs {
  int dimensions = 2;
  GLenum target = GL_TEXTURE_2D;
  GLint level = 0;
  GLint xoffset = 0, yoffset = 0;  // yoffset 0 for 1D
  GLsizei width = 0, height = 1;
};

// The checks that need no context (the error, or GL_NO_ERROR).
GLenum validate_tex_image(const TexImageArgs& args);

// glTexSubImage's and glCopyTexSubImage's checks against the bound level
// (target, level, sizes, the level specified, the rectangle inside it).
GLenum check_tex_sub_image(const Context& context, const TexSubImageArgs& args);

// `upload` by value: executed at once it is moved in and becomes the
// level; a display list passes a copy of its own.
void tex_image(Context& context, const TexImageArgs& args, TexelUpload upload);
void copy_tex_image(Context& context, const TexImageArgs& args, GLint x, GLint y);
void tex_sub_image(Context& context, const TexSubImageArgs& args, const TexelUpload& upload);
void copy_tex_sub_image(Context& context, const TexSubImageArgs& args, GLint x, GLint y);

// Replaces levels base + 1 … of the object (of a cube map: of `face`, the
// face whose base level changed, as GL_GENERATE_MIPMAP works per image) by
// successive 2 × 2 box-filter halvings of its base level (up to 1 × 1 or
// GL_TEXTURE_MAX_LEVEL).
void generate_mipmaps(TextureObject& object, int face = 0);

// GL_TEXTURE_CUBE_MAP_POSITIVE_X … NEGATIVE_Z: the face 0 … 5 (§3.8.6).
std::optional<int> cube_map_face(GLenum target);

// One box-filter halving (§3.8.8 leaves the filter to the implementation):
// each texel the rounded mean of the 2 × 2 (1D: 2) texels it covers, a
// dimension of 1 staying 1; borders are kept from the source's edge.
pipeline::TextureLevel halve_texture_level(const pipeline::TextureLevel& source,
                                           pipeline::TextureTarget target);

}  // namespace candela::gl
