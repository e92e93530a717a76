// Stage 8, the general route (spec 1.5 §4.1.4–§4.1.10): the per-fragment
// operations beyond the depth test, for draws that enable any of them.
//
// Consumes: a span's coloured fragments (the coverage and stipple mask and
//   their colours), the draw's FragmentState and the framebuffer.
// Produces: the stencil, depth and colour writes of the fragments that
//   survive, in the spec's order: alpha test (§4.1.4), stencil test with its
//   three actions (§4.1.5), depth test (§4.1.6), then blending (§4.1.8) or,
//   when enabled instead, the logic op (§4.1.10), colour mask, write.
//
// Blending and logic ops on 8-bit channels are done in integers as llvmpipe
// does them: the source converted to the buffer's 8 bits first (the same
// rounding as a plain write), every product x·y/255 rounded to nearest,
// sums and differences saturated. Other layouts blend in float.
//
// Internal to src/pipeline: fragment.cpp and fragment_phong.cpp call
// complete_span when FragmentState::general is set.
#pragma once

#include <cstdint>

#include "pipeline/fragment.hpp"
#include "pipeline/pixel_image.hpp"
#include "pipeline/smooth_coverage.hpp"

namespace candela::pipeline {

// Fog (§3.10) on the fragments of `mask`: the fog coordinate interpolated
// perspective-correctly, the factor and the blend towards the fog colour
// computed as Mesa's fixed-function fragment program does (LINEAR as
// c·scale + bias with scale = −1/(end − start) and bias = end/(end − start);
// EXP and EXP2 through 2^x; C' = C_fog + f·(C − C_fog)).
void fog_span(const SetupTriangle& triangle, const Fog& fog, int y, int x0, uint64_t mask,
              SpanColors& colors);

// Alpha test: the fragments of `mask` whose alpha passes. In the colour
// buffer's precision, as llvmpipe tests (lp_bld_alpha.c: "alpha testing
// needs to be done in the color buffer precision"): alpha and reference
// converted to 8 bits first for 8-bit layouts (`unorm8`), in float otherwise.
uint64_t alpha_test_span(const AlphaTest& test, bool unorm8, const SpanColors& colors,
                         uint64_t mask);

// Stencil test and actions, then the draw's depth test (which writes the
// passing depths): the fragments that pass both.
uint64_t stencil_and_depth_span(const SetupTriangle& triangle, const FragmentState& state,
                                Framebuffer& framebuffer, int y, int x0, int count, uint64_t mask);

// Replace the colours of the fragments in `mask` by the blended ones, or by
// the logic op of source and destination. `srgb`: the destination is
// sRGB-encoded (GL_FRAMEBUFFER_SRGB), blended in linear.
void blend_span(const Blend& blend, const ColorTarget& target, int y, int x0, uint64_t mask,
                SpanColors& colors, bool srgb = false);
void logic_op_span(uint8_t op, const ColorTarget& target, int y, int x0, uint64_t mask,
                   SpanColors& colors);

// A span of a pixel rectangle (pixel_image.hpp): each fragment the colour
// of the image pixel over its centre, then complete_span.
void image_span(const SetupTriangle& triangle, const PixelImage& image, const FragmentState& state,
                Framebuffer& framebuffer, int y, int x0, int x1);

// Everything after colouring, for fragments `mask` of the span with
// `colors`: tests, blend or logic op, colour mask, write.
// `smooth`: the region of an antialiased point or line (smooth_coverage.hpp),
// whose coverage multiplies alpha after fog.
void complete_span(const SetupTriangle& triangle, const FragmentState& state,
                   Framebuffer& framebuffer, int y, int x0, int count, uint64_t mask,
                   SpanColors& colors, const SmoothShape* smooth = nullptr);

// Exposed for tests: llvmpipe's 8-bit blend arithmetic.
// x · y / 255 for x, y in [0, 255] by Blinn's geometric series with
// rounding, (t + (t >> 8) + 0x80) >> 8 with t = x · y, which llvmpipe's
// lp_build_mul_norm uses: round(x · y / 255) but for 24 of the 65536
// pairs, one less (152 · 229 gives 136, not 137); x · 255 is x.
constexpr uint32_t multiply_unorm8(uint32_t x, uint32_t y) {
  const uint32_t t = x * y;
  return (t + (t >> 8) + 0x80u) >> 8;
}
// The truth-table logic op of LogicOp::op on integers.
constexpr uint32_t apply_logic_op(uint8_t op, uint32_t s, uint32_t d) {
  return ((op & 1u) ? (s & d) : 0u) | ((op & 2u) ? (s & ~d) : 0u) | ((op & 4u) ? (~s & d) : 0u) |
         ((op & 8u) ? (~s & ~d) : 0u);
}

}  // namespace candela::pipeline
