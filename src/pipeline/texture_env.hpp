// Texture environments (OpenGL 1.5 spec §3.8.13): how a unit combines the
// filtered texel with the colour arriving from the previous unit.
//
// Consumes: the incoming colour C_f, A_f (the fragment's primary colour for
//   unit 0, the previous unit's result after it), the texel τ = C_s, A_s of
//   sample_texture (already expanded from its base format, texture.hpp),
//   the unit's mode, environment colour C_c and, for GL_COMBINE, its
//   functions, sources and operands; the texels of every unit (the GL 1.4
//   crossbar sources GL_TEXTUREn) and the primary colour.
// Produces: the unit's result C_v, A_v, clamped to [0, 1].
//
// MODULATE, DECAL, REPLACE, BLEND and ADD follow tables 3.22 and 3.23 by
// base format (ADD: GL 1.3): a format without colour (ALPHA) leaves C_f
// alone, one without alpha (LUMINANCE, RGB) leaves A_f alone, INTENSITY
// blends and adds its alpha too. DECAL is defined for RGB and RGBA only;
// for the other formats the colour passes unchanged, as Mesa does. COMBINE
// is table 3.24 (functions) with the operands of table 3.25 and the scale
// of RGB_SCALE / ALPHA_SCALE, then the clamp.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/texture.hpp"

namespace candela::pipeline {

// The inputs of one unit for one fragment.
struct TextureEnvInputs {
  Vec4 previous;                 // C_f, A_f
  Vec4 primary;                  // the fragment's colour before texturing
  std::span<const Vec4> texels;  // τ of every unit (only enabled ones are read)
  int unit = 0;                  // this unit: texels[unit] is C_s, A_s
};

Vec4 apply_texture_env(const TextureUnit& unit, TextureBaseFormat format,
                       const TextureEnvInputs& in);

// The common case of one enabled unit with a classic mode, for a whole span:
// colours of `mask` replaced by the function of their texels (RGBA at
// texels[4i …]). Chosen once per draw; null for GL_COMBINE.
using ClassicEnvSpan = void (*)(Vec4 env_color, const float* texels, uint64_t mask,
                                SpanColors& colors);
ClassicEnvSpan choose_classic_env_span(TextureEnvMode mode, TextureBaseFormat format);

}  // namespace candela::pipeline
