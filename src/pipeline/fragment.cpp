#include "pipeline/fragment.hpp"

#include <algorithm>
#include <bit>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::pipeline {
namespace {

using raster::DepthFunc;

// The depth functions on stored integers (incoming on the left, §4.1.6);
// kNoDepthTest stands for GL_DEPTH_TEST disabled (no test, no write).
enum class DepthKey : uint8_t {
  kNoDepthTest,
  kNever,
  kLess,
  kEqual,
  kLessEqual,
  kGreater,
  kNotEqual,
  kGreaterEqual,
  kAlways
};

template <DepthKey kKey>
constexpr bool depth_passes(uint32_t incoming, uint32_t stored) {
  if constexpr (kKey == DepthKey::kNever) return false;
  if constexpr (kKey == DepthKey::kLess) return incoming < stored;
  if constexpr (kKey == DepthKey::kEqual) return incoming == stored;
  if constexpr (kKey == DepthKey::kLessEqual) return incoming <= stored;
  if constexpr (kKey == DepthKey::kGreater) return incoming > stored;
  if constexpr (kKey == DepthKey::kNotEqual) return incoming != stored;
  if constexpr (kKey == DepthKey::kGreaterEqual) return incoming >= stored;
  return true;
}

// Step 3: tests the pixels in `mask`, writes passing depths, returns the
// survivors.
template <DepthKey kKey>
uint64_t depth_test_span(const SetupTriangle& triangle, const FragmentState& state,
                         DepthTarget& depth, int y, int x0, int count, uint64_t mask) {
  uint32_t* row = depth.values.data() + static_cast<size_t>(y) * static_cast<size_t>(depth.width) +
                  static_cast<size_t>(x0);
  // Incoming depths for the whole span first (a loop without branches the
  // compiler can vectorise), then the test on the covered pixels.
  std::array<uint32_t, kMaxSpanPixels> incoming;
  const double z0 = triangle.depth_at(x0, y), z_step = triangle.z_dx;
  int i = 0;
#if defined(__SSE2__)
  if (state.depth_bits <= 24) {
    // quantize_depth four pixels at a time: the plane in double, then float
    // clamp, scale and round to nearest even (cvtps2dq), as the scalar path.
    const __m128 low = _mm_set1_ps(std::max(state.depth_min, 0.0f));
    const __m128 high = _mm_set1_ps(std::min(state.depth_max, 1.0f));
    const __m128 scale = _mm_set1_ps(static_cast<float>((1u << state.depth_bits) - 1u));
    for (; i + 4 <= count; i += 4) {
      const __m128d a = _mm_set_pd(z0 + z_step * (i + 1), z0 + z_step * i);
      const __m128d b = _mm_set_pd(z0 + z_step * (i + 3), z0 + z_step * (i + 2));
      const __m128 z = _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
      const __m128 clamped = _mm_min_ps(_mm_max_ps(z, low), high);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(incoming.data() + i),
                       _mm_cvtps_epi32(_mm_mul_ps(clamped, scale)));
    }
  }
#endif
  for (; i < count; ++i) {
    const auto z = static_cast<float>(z0 + z_step * i);
    incoming[static_cast<size_t>(i)] =
        quantize_depth(std::clamp(z, state.depth_min, state.depth_max), state.depth_bits);
  }
  uint64_t passed = 0;
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int k = std::countr_zero(bits);
    const uint32_t value = incoming[static_cast<size_t>(k)];
    if (!depth_passes<kKey>(value, row[k])) continue;
    passed |= uint64_t{1} << k;
    if (state.depth_write) row[k] = value;
  }
  return passed;
}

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
    for (int i = 0; i < count; ++i) {
      const auto fi = static_cast<float>(i);
      const float w = 1.0f / (w0 + w_dx * fi);
      const auto k = static_cast<size_t>(i);
      out.r[k] = (r0 + c[0].dx * fi) * w;
      out.g[k] = (g0 + c[1].dx * fi) * w;
      out.b[k] = (b0 + c[2].dx * fi) * w;
      out.a[k] = (a0 + c[3].dx * fi) * w;
    }
  }
}

template <bool kSmooth, DepthKey kKey>
void process_span(const SetupTriangle& triangle, const FragmentState& state,
                  Framebuffer& framebuffer, int y, int x0, int x1) {
  const int count = x1 - x0;
  uint64_t mask = count >= kMaxSpanPixels ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
  // 1. Ownership and scissor: the span lies inside state.clip already.
  // 2. Polygon stipple.
  if (state.stipple && triangle.filled_polygon)
    mask &= stipple_mask(state.stipple_rows, x0, y, count);
  // 3. Depth test.
  if constexpr (kKey != DepthKey::kNoDepthTest)
    mask = depth_test_span<kKey>(triangle, state, framebuffer.depth, y, x0, count, mask);
  if (mask == 0) return;
  // 4. Colour.
  SpanColors colors;
  shade_span<kSmooth>(triangle, y, x0, count, colors);
  // 5. Colour mask and write.
  state.write_color(framebuffer.color, y, x0, count, mask, colors, state.color_mask);
}

template <bool kSmooth>
SpanFunction choose_depth(DepthKey key) {
  switch (key) {
    case DepthKey::kNoDepthTest:
      return process_span<kSmooth, DepthKey::kNoDepthTest>;
    case DepthKey::kNever:
      return process_span<kSmooth, DepthKey::kNever>;
    case DepthKey::kLess:
      return process_span<kSmooth, DepthKey::kLess>;
    case DepthKey::kEqual:
      return process_span<kSmooth, DepthKey::kEqual>;
    case DepthKey::kLessEqual:
      return process_span<kSmooth, DepthKey::kLessEqual>;
    case DepthKey::kGreater:
      return process_span<kSmooth, DepthKey::kGreater>;
    case DepthKey::kNotEqual:
      return process_span<kSmooth, DepthKey::kNotEqual>;
    case DepthKey::kGreaterEqual:
      return process_span<kSmooth, DepthKey::kGreaterEqual>;
    case DepthKey::kAlways:
      return process_span<kSmooth, DepthKey::kAlways>;
  }
  return process_span<kSmooth, DepthKey::kNoDepthTest>;
}

DepthKey depth_key(DepthFunc func) {
  const auto index = static_cast<uint32_t>(func) - static_cast<uint32_t>(DepthFunc::kNever);
  return index < 8 ? static_cast<DepthKey>(index + 1) : DepthKey::kNever;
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

FragmentState make_fragment_state(const DrawState& state, const Framebuffer& framebuffer) {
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
  const DepthKey key = f.depth_test ? depth_key(state.depth_func) : DepthKey::kNoDepthTest;
  f.triangle_span =
      state.shade_model == ShadeModel::kSmooth ? choose_depth<true>(key) : choose_depth<false>(key);
  return f;
}

}  // namespace candela::pipeline
