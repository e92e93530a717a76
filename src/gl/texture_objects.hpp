// Texture objects (OpenGL 1.5 spec §3.8.12): naming, binding, deleting,
// the copy-on-write of their images, and completeness (§3.8.10).
//
// Consumes: the context's TextureObjects and per-unit bindings
// (gl/texture_state.hpp).
// Produces: the object bound to a unit and target, images safe to change
// (a copy when a draw still holds the current one), and the levels a
// complete texture samples.
#pragma once

#include <optional>

#include "gl/context.hpp"

namespace candela::gl {

// GL_TEXTURE_1D … GL_TEXTURE_CUBE_MAP, or nothing for another enum.
std::optional<TextureBindingTarget> binding_target(GLenum target);
GLenum binding_target_enum(TextureBindingTarget target);

// The unit glActiveTexture selected (0 … kMaxTextureUnits − 1).
int active_unit(const Context& context);

// The object bound to `unit`'s `target` (the default object for name 0).
TextureObject& bound_texture(Context& context, int unit, TextureBindingTarget target);
const TextureObject& bound_texture(const Context& context, int unit, TextureBindingTarget target);

// glGenTextures / glBindTexture / glDeleteTextures / glIsTexture, errors
// included (n < 0: GL_INVALID_VALUE; binding a name to another target than
// its first: GL_INVALID_OPERATION; inside glBegin: GL_INVALID_OPERATION).
void gen_textures(Context& context, GLsizei n, GLuint* names);
void bind_texture(Context& context, GLenum target, GLuint name);
void delete_textures(Context& context, GLsizei n, const GLuint* names);
bool is_texture(const Context& context, GLuint name);

// The object's image, ready to be changed: the same one when no draw holds
// it, else a copy that replaces it (texture.hpp's ownership rule).
pipeline::TextureImage& mutable_image(TextureObject& object);

// Before a command changes the object's image: when draws still hold it,
// lets the pipeline finish them, so the image is usually changed in place
// instead of copied (a copy of a large texture costs more than the wait:
// fresh pages for every texel; Mesa's llvmpipe waits too).
void release_image_from_draws(Context& context, const TextureObject& object);

// Stores `level` with its format, growing the level list as needed, and
// keeps image->format the base level's base format.
// `face`: a cube map's face (0 … 5, §3.8.6), 0 for the other targets.
void store_level(TextureObject& object, int level, pipeline::TextureLevel&& texels,
                 TextureLevelFormat format, int face = 0);
// After GL_TEXTURE_BASE_LEVEL changes: image->format follows the base level.
void sync_image_format(TextureObject& object);

bool min_filter_uses_mipmaps(GLenum min_filter);

// §3.8.10: the last level a complete texture samples (base level when the
// minification filter takes no mipmaps), or nothing when it is incomplete.
// A cube map must be cube complete as well: every face's base level
// square, of one size, border and internal format, and (mipmapped) every
// face's chain complete.
std::optional<int> complete_max_level(const TextureObject& object);

}  // namespace candela::gl
