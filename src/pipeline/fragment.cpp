#include "pipeline/fragment.hpp"

#include <algorithm>
#include <bit>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "pipeline/fragment_depth.hpp"
#include "pipeline/fragment_ops.hpp"
#include "pipeline/fragment_phong.hpp"
#include "pipeline/fragment_texture.hpp"
#include "pipeline/multisample.hpp"
#include "pipeline/smooth_coverage.hpp"

namespace candela::pipeline {
namespace {

// Step 4: colours of the span. Smooth: the planes of colour/w and 1/w
// divided per pixel (perspective-correct, §3.5.1, as llvmpipe); flat: the
// constant planes of the provoking colour.
template <bool kSmooth>
void shade_span(const SetupTriangle& triangle, int y, int x0, int count, SpanColors& out) {
  const std::array<Plane, 4>& c = triangle.color_over_w;
  if constexpr (!kSmooth) {
    std::fill_n(out.r.begin(), count, c[0].origin);
    std::fill_n(out.g.begin(), count, c[1].origin);
    std::fill_n(out.b.begin(), count, c[2].origin);
    std::fill_n(out.a.begin(), count, c[3].origin);
  } else {
    const float w0 = triangle.inverse_w.at(x0, y), w_dx = triangle.inverse_w.dx;
    const float r0 = c[0].at(x0, y), g0 = c[1].at(x0, y), b0 = c[2].at(x0, y), a0 = c[3].at(x0, y);
    // 1/w constant along the row (glOrtho, affine): w0 + w_dx·i is then the
    // same float for every i >= 0, so one division serves the whole span.
    const bool constant_w = w_dx == 0.0f;
    const float w_constant = 1.0f / (w0 + w_dx * 0.0f);
#if defined(__SSE2__)
    // Four pixels at a time with the scalar loop's operations in the same
    // order (IEEE per lane: identical values). Lanes past `count` stay in
    // the arrays and are never read.
    static_assert(kMaxSpanPixels % 4 == 0);
    const __m128 vw0 = _mm_set1_ps(w0), vw_dx = _mm_set1_ps(w_dx), one = _mm_set1_ps(1.0f);
    const __m128 vr0 = _mm_set1_ps(r0), vg0 = _mm_set1_ps(g0), vb0 = _mm_set1_ps(b0);
    const __m128 va0 = _mm_set1_ps(a0), vw = _mm_set1_ps(w_constant);
    const __m128 r_dx = _mm_set1_ps(c[0].dx), g_dx = _mm_set1_ps(c[1].dx);
    const __m128 b_dx = _mm_set1_ps(c[2].dx), a_dx = _mm_set1_ps(c[3].dx);
    for (int i = 0; i < count; i += 4) {
      const __m128 fi =
          _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(i), _mm_set_epi32(3, 2, 1, 0)));
      const __m128 w = constant_w ? vw : _mm_div_ps(one, _mm_add_ps(vw0, _mm_mul_ps(vw_dx, fi)));
      const auto k = static_cast<size_t>(i);
      _mm_storeu_ps(&out.r[k], _mm_mul_ps(_mm_add_ps(vr0, _mm_mul_ps(r_dx, fi)), w));
      _mm_storeu_ps(&out.g[k], _mm_mul_ps(_mm_add_ps(vg0, _mm_mul_ps(g_dx, fi)), w));
      _mm_storeu_ps(&out.b[k], _mm_mul_ps(_mm_add_ps(vb0, _mm_mul_ps(b_dx, fi)), w));
      _mm_storeu_ps(&out.a[k], _mm_mul_ps(_mm_add_ps(va0, _mm_mul_ps(a_dx, fi)), w));
    }
#else
    const float r_dx = c[0].dx, g_dx = c[1].dx, b_dx = c[2].dx, a_dx = c[3].dx;
    for (int i = 0; i < count; ++i) {
      const auto fi = static_cast<float>(i);
      const float w = constant_w ? w_constant : 1.0f / (w0 + w_dx * fi);
      const auto k = static_cast<size_t>(i);
      out.r[k] = (r0 + r_dx * fi) * w;
      out.g[k] = (g0 + g_dx * fi) * w;
      out.b[k] = (b0 + b_dx * fi) * w;
      out.a[k] = (a0 + a_dx * fi) * w;
    }
#endif
  }
}

template <bool kSmooth, DepthKey kKey>
void process_span(const SetupTriangle& triangle, const FragmentState& state,
                  Framebuffer& framebuffer, int y, int x0, int x1) {
  const int count = x1 - x0;
  // 1–3. Ownership and scissor, polygon stipple, depth test.
  const uint64_t mask = surviving_fragments<kKey>(triangle, state, framebuffer.depth, y, x0, count);
  if (mask == 0) return;
  // 4. Colour.
  SpanColors colors;
  shade_span<kSmooth>(triangle, y, x0, count, colors);
  // 5. Colour mask and write.
  state.write_color(framebuffer.color, y, x0, count, mask, colors, state.color_mask);
}

// The general route (fragment_ops.hpp): colour every covered fragment,
// then the tests in the spec's order, then blending or the logic op.
template <bool kSmooth>
void process_span_general(const SetupTriangle& triangle, const FragmentState& state,
                          Framebuffer& framebuffer, int y, int x0, int x1) {
  const int count = x1 - x0;
  const uint64_t mask =
      surviving_fragments<DepthKey::kNoDepthTest>(triangle, state, framebuffer.depth, y, x0, count);
  if (mask == 0) return;
  SpanColors colors;
  shade_span<kSmooth>(triangle, y, x0, count, colors);
  complete_span(triangle, state, framebuffer, y, x0, count, mask, colors);
}

// The span of a triangle with extras: colour, then each unit's texture
// function (§3.8), then the rest of the general route (fog, the coverage of
// an antialiased primitive, the tests …).
template <bool kSmooth>
void process_span_extras(const SetupTriangle& triangle, const SpanExtras& extras,
                         const FragmentState& state, Framebuffer& framebuffer, int y, int x0,
                         int x1) {
  const int count = x1 - x0;
  const uint64_t mask =
      surviving_fragments<DepthKey::kNoDepthTest>(triangle, state, framebuffer.depth, y, x0, count);
  if (mask == 0) return;
  SpanColors colors;
  shade_span<kSmooth>(triangle, y, x0, count, colors);
  if (extras.textured && state.texturing) {
    texture_span(triangle, *extras.textured, *state.texturing, y, x0, mask, colors);
    if (state.colour_sum_after_texturing)
      add_secondary_span(triangle, *extras.textured, y, x0, mask, colors);
  }
  complete_span(triangle, state, framebuffer, y, x0, count, mask, colors, extras.smooth);
}

DepthSpanFunction choose_depth_test(DepthKey key) {
  if (key == DepthKey::kNoDepthTest) return nullptr;
  return with_depth_key(key,
                        []<DepthKey kKey>() -> DepthSpanFunction { return depth_test_span<kKey>; });
}

template <bool kSmooth>
SpanFunction choose_depth(DepthKey key) {
  return with_depth_key(
      key, []<DepthKey kKey>() -> SpanFunction { return process_span<kSmooth, kKey>; });
}

// §3.2.1, §4.1.3: what a framebuffer with samples does with the draw's
// multisample state; nothing without samples.
void set_multisample_state(const Multisample& multisample, const Framebuffer& framebuffer,
                           FragmentState& f) {
  if (framebuffer.samples == nullptr || !framebuffer.samples->active()) return;
  f.samples = framebuffer.samples->samples();
  f.multisample = multisample.enabled;
  if (!multisample.enabled) return;
  if (multisample.sample_coverage)
    f.sample_mask =
        sample_coverage_mask(multisample.coverage_value, multisample.coverage_invert, f.samples);
  f.alpha_to_coverage = multisample.alpha_to_coverage;
  f.alpha_to_one = multisample.alpha_to_one;
}

}  // namespace

uint64_t stipple_mask(const std::array<uint32_t, 32>& rows, int x0, int y, int count) {
  const uint32_t row = rows[static_cast<size_t>(y & 31)];
  // Bit c of `reversed` is pattern column c, so pixel x uses bit (x mod 32).
  uint32_t reversed = 0;
  for (int bit = 0; bit < 32; ++bit) reversed |= ((row >> (31 - bit)) & 1u) << bit;
  const uint64_t doubled = (uint64_t{reversed} << 32) | reversed;
  const int shift = x0 & 31;
  // Pixels x0 … x0+63: rotate the 64-bit pattern (period 32) to start at x0.
  const uint64_t pattern = shift == 0 ? doubled : (doubled >> shift) | (doubled << (64 - shift));
  return count >= 64 ? pattern : pattern & ((uint64_t{1} << count) - 1);
}

FragmentState make_fragment_state(const DrawState& state, const Framebuffer& framebuffer,
                                  bool general) {
  FragmentState f;
  f.clip = framebuffer.bounds();
  if (state.scissor_enabled) f.clip = raster::intersect(f.clip, state.scissor);
  f.stipple = state.polygon_stipple.enabled;
  f.stipple_rows = state.polygon_stipple.rows;
  const DepthTarget& depth = framebuffer.depth;
  const bool has_depth =
      depth.bits > 0 && depth.width == framebuffer.width() &&
      depth.height == framebuffer.height() &&
      depth.values.size() >= static_cast<size_t>(depth.width) * static_cast<size_t>(depth.height);
  f.depth_test = state.depth_test_enabled && has_depth;
  f.depth_write = state.depth_mask;
  f.depth_bits = depth.bits;
  f.depth_min = static_cast<float>(
      std::clamp(std::min(state.viewport.depth_near, state.viewport.depth_far), 0.0, 1.0));
  f.depth_max = static_cast<float>(
      std::clamp(std::max(state.viewport.depth_near, state.viewport.depth_far), 0.0, 1.0));
  f.color_mask = state.color_mask;
  f.write_color = color_span_writer(framebuffer.color.format, state.color_mask);
  f.fog = state.fog;
  f.alpha_test = state.alpha_test;
  f.stencil = state.stencil;
  f.stencil.enabled = state.stencil.enabled && framebuffer.stencil.bits > 0 &&
                      framebuffer.stencil.width == framebuffer.width() &&
                      framebuffer.stencil.height == framebuffer.height();
  f.blend = state.blend;
  f.logic_op = state.logic_op;
  if (!general) f.texturing = make_fragment_texturing(state.textures);
  f.colour_sum_after_texturing = f.texturing && colour_sum_after_texturing(state);
  set_multisample_state(state.multisample, framebuffer, f);
  f.srgb = framebuffer.color.srgb && state.framebuffer_srgb;
  f.dither = framebuffer.color.dither && state.dither && !is_float_format(framebuffer.color.format);
  f.channel_bits = color_channel_bits(framebuffer.color.format);
  // Under multisampling, points and lines are rasterized by their regions
  // whatever GL_POINT_SMOOTH and GL_LINE_SMOOTH say, and polygons ignore
  // GL_POLYGON_SMOOTH (§3.3.3, §3.4.4, §3.5.6).
  const bool smooth_primitives =
      (state.point_smooth || state.line_smooth || state.polygon_smooth) && !f.multisample;
  f.general = general || f.texturing || smooth_primitives || f.fog.enabled ||
              f.alpha_test.enabled || f.stencil.enabled || f.blend.enabled || f.logic_op.enabled ||
              f.alpha_to_coverage || f.alpha_to_one || f.srgb || f.dither;
  const DepthKey key = f.depth_test ? depth_key(state.depth_func) : DepthKey::kNoDepthTest;
  const bool smooth = state.shade_model != ShadeModel::kFlat;
  // The extras route is the general one; multisampled points and lines take
  // it whatever the draw's state (their regions are extras).
  f.depth_span = choose_depth_test(key);
  f.extras_span = smooth ? process_span_extras<true> : process_span_extras<false>;
  // GL_PHONG_WIN without lighting shades like GL_SMOOTH (docs/extensions.md).
  if (f.general) {
    f.triangle_span = smooth ? process_span_general<true> : process_span_general<false>;
  } else {
    f.triangle_span = smooth ? choose_depth<true>(key) : choose_depth<false>(key);
  }
  if (state.shade_model == ShadeModel::kPhong && state.lighting.enabled)
    f.phong_span = choose_phong_span(key, f.general);
  return f;
}

}  // namespace candela::pipeline
