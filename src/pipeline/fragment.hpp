// Stage 8: per-fragment operations (spec §4.1), span by span.
//
// Consumes: a covered span [x0, x1) of window row y (at most 64 pixels, inside
//   one tile) of a SetupTriangle, and the draw's FragmentState.
// Produces: colour and depth written into the framebuffer.
//
// The operations, in the spec's order; each is one step of process_span()
// in fragment.cpp, applied to a 64-bit coverage mask:
//   1. pixel ownership and scissor (§4.1.1–2): folded into the rectangle
//      setup clips to (FragmentState::clip), so no pixel outside arrives;
//   2. polygon stipple (§3.5.2, a rasterization step of filled polygons
//      only, applied here to the mask);
//   3. depth test (§4.1.6) on the integer depth buffer, depth interpolated
//      in window space and quantised as llvmpipe does, with glDepthMask;
//   4. colour: flat (provoking vertex) or smooth (perspective-correct, as
//      llvmpipe interpolates colours);
//   5. colour mask and the write in the target's format (framebuffer.hpp).
// With the alpha test (§4.1.4), the stencil test (§4.1.5), blending
// (§4.1.8) or a logic op (§4.1.10) on, a draw takes the general route of
// fragment_ops.hpp instead: colour first, then alpha test, stencil and
// depth tests, blending or logic op, colour mask and write. Dithering
// (§4.1.9) is accepted and not applied, as llvmpipe does not apply it.
// One span function is chosen per draw from {flat, smooth} × {no depth
// test, each of the 8 depth functions}: no per-pixel state branches. Lit
// draws under Phong shading (GL_PHONG_WIN) also get a per-fragment lighting
// span function (fragment_phong.hpp) for their filled triangles, which the
// rasterizer calls for triangles that carry Phong planes.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "pipeline/draw_state.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/setup.hpp"

namespace candela::pipeline {

struct FragmentState;
struct PhongTriangle;
struct PhongLighting;
struct FragmentTexturing;
struct TexturedTriangle;
struct SmoothShape;

// What a triangle may carry beside its planes (the scene's side arrays):
// texture coordinate planes and an antialiased point's or line's region.
struct SpanExtras {
  const TexturedTriangle* textured = nullptr;
  const SmoothShape* smooth = nullptr;
};

using SpanFunction = void (*)(const SetupTriangle& triangle, const FragmentState& state,
                              Framebuffer& framebuffer, int y, int x0, int x1);
using DepthSpanFunction = uint64_t (*)(const SetupTriangle& triangle, const FragmentState& state,
                                       DepthTarget& depth, int y, int x0, int count, uint64_t mask);
// `extras.textured`: the triangle's texture planes when the draw is
// textured (the general route then textures the lit colours), else null.
using PhongSpanFunction = void (*)(const SetupTriangle& triangle, const PhongTriangle& phong,
                                   const PhongLighting& lighting, const SpanExtras& extras,
                                   const FragmentState& state, Framebuffer& framebuffer, int y,
                                   int x0, int x1);
using ExtrasSpanFunction = void (*)(const SetupTriangle& triangle, const SpanExtras& extras,
                                    const FragmentState& state, Framebuffer& framebuffer, int y,
                                    int x0, int x1);

struct FragmentState {
  raster::PixelRect clip;  // framebuffer ∩ scissor
  bool stipple = false;
  std::array<uint32_t, 32> stipple_rows{};
  bool depth_test = false;
  bool depth_write = false;
  int depth_bits = 0;
  float depth_min = 0, depth_max = 1;  // the depth range: window z is clamped to it
  std::array<bool, 4> color_mask{true, true, true, true};
  // The operations of fragment_ops.hpp. `general`: one of them is on, so
  // spans take the general route (colour first, then alpha, stencil and
  // depth tests, blending or logic op), with the draw's depth test in
  // `depth_span` (nullptr: no depth test).
  Fog fog;
  AlphaTest alpha_test;
  StencilTest stencil;
  Blend blend;
  LogicOp logic_op;
  // Multisampling (multisample.hpp), when the framebuffer has samples:
  // rasterize at the sample positions (GL_MULTISAMPLE), the samples a
  // fragment may reach (bit s: sample s; glSampleCoverage), and the alpha
  // operations of §4.1.3, which take the general route.
  int samples = 0;
  bool multisample = false;
  uint32_t sample_mask = ~0u;
  bool alpha_to_coverage = false;
  bool alpha_to_one = false;
  // The display stage (fragment_display.hpp): encode to sRGB (blending then
  // decodes the destination), dither to the buffer's channel bits.
  bool srgb = false;
  bool dither = false;
  std::array<int, 4> channel_bits{};
  bool general = false;
  DepthSpanFunction depth_span = nullptr;
  ColorSpanWriter write_color = nullptr;
  SpanFunction triangle_span = nullptr;
  PhongSpanFunction phong_span =
      nullptr;  // lit draws under GL_PHONG_WIN only
                // Texturing (fragment_texture.hpp): null when no unit is enabled. Textured
  // draws and draws of antialiased points or lines take the general route,
  // and their triangles that carry extras go through `extras_span`.
  std::shared_ptr<const FragmentTexturing> texturing;
  // §3.9: the secondary colour is added after texturing (its planes are the
  // textured triangle's kSecondarySlot).
  bool colour_sum_after_texturing = false;
  ExtrasSpanFunction extras_span = nullptr;
};

// `general`: take the general route (fragment_ops.hpp) whatever the state,
// as pixel rectangles do.
FragmentState make_fragment_state(const DrawState& state, const Framebuffer& framebuffer,
                                  bool general = false);

// The polygon stipple bits of pixels x0 … x0 + count − 1 of row y (bit i for
// pixel x0 + i): pattern bit (x mod 32, y mod 32), MSB first in each row.
uint64_t stipple_mask(const std::array<uint32_t, 32>& rows, int x0, int y, int count);

}  // namespace candela::pipeline
