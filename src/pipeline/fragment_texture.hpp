// Texturing in the fragment stage (OpenGL 1.5 spec §3.8, after the
// fragment's colour and before fog, §3.9–3.10): the set-up of texture
// coordinate planes (stage 5) and the texturing of a span's colours
// (stage 8).
//
// Consumes: for each triangle of a textured draw, the window positions and
//   1/w of its vertices (setup.hpp) and their texture coordinates (s, t, r,
//   q) per unit; per draw, the TextureUnits (texture.hpp).
// Produces: TexturedTriangle (planes of coordinate/w over pixel centres, as
//   the colour planes) and, per span, each fragment's colour after every
//   enabled unit's texture function (texture_env.hpp), in unit order.
//
// Per fragment and unit: (s, t, r, q) interpolated perspective-correctly
// (§3.5.1), then s/q, t/q (the projective division of §3.8); λ from the
// differences of s/q, t/q over the fragment's 2×2 quad (pixels (x & ~1,
// y & ~1) and their right and upper neighbours), one λ per quad as llvmpipe
// computes it (the spec allows any approximation of the derivatives,
// §3.8.8); the texel (texture_sample.hpp); the texture function.
// Texturing is kept beside the triangles (like Phong planes) so that
// untextured triangles stay small; textured draws take the general route
// of fragment_ops.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "pipeline/fragment_texture_cube.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/texture.hpp"
#include "pipeline/texture_env.hpp"
#include "pipeline/texture_sample.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

// A vertex's texture coordinates, unit by unit, and in slot
// kSecondarySlot its secondary colour (R, G, B, 0) when the colour sum comes
// after texturing (draw_state.hpp colour_sum_after_texturing): its planes
// are set up as a unit's are. Bit kSecondarySlot of a plane mask asks for
// that slot.
inline constexpr int kSecondarySlot = kMaxTextureUnits;
inline constexpr uint32_t kSecondaryPlanes = 1u << kSecondarySlot;
using TextureVertex = std::array<Vec4, kMaxTextureUnits + 1>;

// `back`: the back secondary colour (two-sided lighting, back faces).
TextureVertex texture_vertex_of(const ClipSpaceVertex& vertex, bool back = false);

// What a draw's textured fragments share.
struct FragmentTexturing {
  std::array<TextureUnit, kMaxTextureUnits> units;
  std::array<PreparedTexture, kMaxTextureUnits> prepared;  // of units[i]'s image and sampler
  uint32_t enabled_units = 0;                              // bit i: units[i].enabled()
  uint32_t lod_units = 0;  // bit i: unit i needs λ (texture_needs_lod)
  // bit i: unit i samples a cube map, through cube_faces[i] (the span
  // routine of fragment_texture_cube.hpp instead of prepared[i]).
  uint32_t cube_units = 0;
  std::array<CubeFaces, kMaxTextureUnits> cube_faces{};
  // One unit with a classic texture function: its span routine
  // (texture_env.hpp), else null (the functions run fragment by fragment).
  ClassicEnvSpan single_unit_env = nullptr;
};

// Null when no unit is enabled.
std::shared_ptr<const FragmentTexturing> make_fragment_texturing(
    const std::array<TextureUnit, kMaxTextureUnits>& units);

struct TexturedTriangle {
  // (s, t, r, q) / w per unit, then the secondary colour / w.
  std::array<std::array<Plane, 4>, kMaxTextureUnits + 1> over_w{};
};

// Planes through the three (unsnapped) window positions; units not in
// `enabled_units` are left zero. `flat_w`: the triangle's 1/w plane is
// constant (window-space primitives), so coordinates are affine.
TexturedTriangle setup_textured_triangle(const std::array<const WindowVertex*, 3>& window,
                                         const std::array<const TextureVertex*, 3>& coords,
                                         uint32_t enabled_units);

// The same for a primitive whose coordinates are constant (a point).
TexturedTriangle constant_textured_triangle(const TextureVertex& coords, float inverse_w,
                                            uint32_t enabled_units);

// §3.9, the colour sum after texturing: adds the secondary colour planes of
// `textured` to the fragments of `mask`, clamped to [0, 1].
void add_secondary_span(const SetupTriangle& triangle, const TexturedTriangle& textured, int y,
                        int x0, uint64_t mask, SpanColors& colors);

// Replaces the colours of the fragments of `mask` (bit i: pixel x0 + i of
// row y) by the textured ones.
void texture_span(const SetupTriangle& triangle, const TexturedTriangle& textured,
                  const FragmentTexturing& texturing, int y, int x0, uint64_t mask,
                  SpanColors& colors);

}  // namespace candela::pipeline
