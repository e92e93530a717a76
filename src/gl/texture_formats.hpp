// Texture internal formats (OpenGL 1.5 spec §3.8.1, tables 3.15–3.16) and
// the texel conversions around them: client RGBA to a texel of a base
// format as texture.hpp stores it, and back to R, G, B, A for
// glGetTexImage (§6.1.4, table 6.1).
//
// Consumes: internal format enums, 8-bit RGBA (R | G << 8 | B << 16 | A << 24).
// Produces: pipeline::TextureBaseFormat, stored texels, component sizes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "gl/gl_headers.hpp"
#include "pipeline/texture.hpp"

namespace candela::gl {

// The base format of an internal format of GL 1.x (1–4, the unsized and
// sized colour formats, the GL 1.3 generic compressed ones), or nothing.
std::optional<pipeline::TextureBaseFormat> base_format_of(GLint internal_format);

// An RGBA texel as the base format keeps and expands it (§3.8.1 picks the
// components, table 3.23 reads them): luminance L → (L, L, L, 1),
// intensity → (I, I, I, I), alpha → (0, 0, 0, A), RGB → (R, G, B, 1).
uint32_t texel_of_base_format(pipeline::TextureBaseFormat base, uint32_t rgba);

// texel_of_base_format over a whole image, the format chosen once.
void texels_of_base_format(pipeline::TextureBaseFormat base, uint32_t* texels, size_t count);

// A stored texel's components as glGetTexImage assigns them (table 6.1):
// L and I → R, the absent ones 0 (alpha 1), as Mesa reads them back.
uint32_t texel_for_readback(pipeline::TextureBaseFormat base, uint32_t texel);

// GL_TEXTURE_RED_SIZE … GL_TEXTURE_INTENSITY_SIZE: 8 for a component the
// base format has (Candela stores 8 bits), 0 otherwise; nothing for
// another pname.
std::optional<int> texture_component_size(pipeline::TextureBaseFormat base, GLenum pname);

inline uint32_t pack_rgba8(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return r | g << 8 | b << 16 | a << 24;
}

}  // namespace candela::gl
