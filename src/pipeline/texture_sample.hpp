// Texture sampling (OpenGL 1.5 spec §3.8.7–§3.8.9): wrap modes, the level
// of detail, the minification and magnification filters and mipmap level
// selection, for one texture coordinate.
//
// Consumes: a TextureImage and its TextureSampler (texture.hpp), the
//   coordinates (s, t, r) after the division by q (r read by 3D textures
//   only), and the level of detail λ
//   (texture_lod below) of the fragment.
// Produces: the filtered texel τ as RGBA in [0, 1] (texels are 8-bit and
//   already expanded from their base format, texture.hpp).
//
// The equations, as the spec writes them, with u = s·w, v = t·h:
// - λ' = log2 ρ + bias, ρ = max(√((∂u/∂x)² + (∂v/∂x)²), √((∂u/∂y)² +
//   (∂v/∂y)²)) (equation 3.17 and the "max" of 3.18's choice), clamped to
//   [TEXTURE_MIN_LOD, TEXTURE_MAX_LOD]; λ > c is minification, with c = 0.5
//   when the magnification filter is LINEAR and the minification filter
//   NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR, else c = 0 (§3.8.9);
//   For a 3D texture w = r·d enters ρ as a third term (equation 3.17).
// - NEAREST: the texel (⌊u⌋, ⌊v⌋) after wrapping; LINEAR: the 2×2 texels
//   around (u − ½, v − ½) weighted by the fractions α, β (equation 3.21;
//   3D: the 2×2×2 texels around (u − ½, v − ½, w − ½) with γ as well),
//   texels outside the image (CLAMP, CLAMP_TO_BORDER) being the border
//   texel or, without one, the border colour;
// - *_MIPMAP_NEAREST: level d = base + ⌈λ + ½⌉ − 1 (base for λ ≤ ½),
//   *_MIPMAP_LINEAR: levels ⌊λ⌋ and ⌊λ⌋ + 1 blended by frac λ, each level
//   clamped to max_level (equations 3.22–3.23).
// Like llvmpipe's sampler for 8-bit textures, the filter weights are
// quantised to 8 bits (1/256 steps) before they are applied.
#pragma once

#include <cstdint>

#include "core/vec.hpp"
#include "pipeline/texture.hpp"

namespace candela::pipeline {

// ρ in texels of the base level from the screen-space derivatives of s, t
// and (3D textures) r, then λ (before the bias and the clamp).
float texture_lod(const TextureImage& image, const TextureSampler& sampler, float ds_dx,
                  float dt_dx, float ds_dy, float dt_dy, float dr_dx = 0.0f, float dr_dy = 0.0f);

// Whether λ is needed: the filters differ or a mipmap filter is used.
bool texture_needs_lod(const TextureSampler& sampler);

// A texture and sampler with the per-draw choices made: the levels in use,
// the border colour as a texel, and the span sampler (a fast one for 2D
// images without border under REPEAT / CLAMP_TO_EDGE, whose taps are
// always inside the image, with the filters inlined; a 3D one; the general
// one otherwise). `image` must outlive it.
struct PreparedTexture;
// τ of the fragments of `mask`: RGBA at out[4i … 4i + 3] for (s[i], t[i],
// r[i]) at λ lod[i] (other entries untouched; r is read by 3D textures
// only, and may be null for the others).
using SpanSampler = void (*)(const PreparedTexture& texture, const float* s, const float* t,
                             const float* r, const float* lod, uint64_t mask, float* out);
struct PreparedTexture {
  const TextureImage* image = nullptr;
  const std::vector<TextureLevel>* levels = nullptr;  // image's (a cube map: one face's)
  TextureSampler sampler;
  Vec4 border;  // the border colour as a texel of the format, 0 … 255
  bool one_d = false;
  bool three_d = false;        // the coordinates include r (TextureTarget::k3d)
  int base = 0, last = -1;     // the levels sampled
  float mag_threshold = 0.0f;  // c of §3.8.9: λ ≤ c magnifies
  SpanSampler sample_span = nullptr;
};

PreparedTexture prepare_texture(const TextureImage& image, const TextureSampler& sampler);

// One face of a cube map (§3.8.6) as a 2D texture, both axes
// CLAMP_TO_EDGE whatever the object's wrap modes: the filters stay inside
// the face. That is llvmpipe's rule (gallium has no texture borders, so
// the other modes cannot join faces anyway) and what the conformance
// programs compare; §3.8.6 hands (s, t) to the rules of §3.8.7–3.8.9 with
// the object's wrap modes, which differs under REPEAT only in the last
// half texel of a face (LINEAR) or at s or t exactly 1 (NEAREST).
PreparedTexture prepare_cube_face(const TextureImage& image, const TextureSampler& sampler,
                                  int face);

// τ for (s, t, r) at level of detail `lod` (texture_lod's value; bias and
// clamps are applied here). NaN coordinates sample texel 0 of each axis.
Vec4 sample_texture(const TextureImage& image, const TextureSampler& sampler, float s, float t,
                    float lod, float r = 0.0f);

}  // namespace candela::pipeline
