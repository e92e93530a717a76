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

#if defined(__SSE2__)
// depth_passes on four lanes at once: all-ones lanes pass. The stored values
// are any uint32, so both sides are biased by 2^31 to compare unsigned with
// the signed SSE2 compares.
template <DepthKey kKey>
__m128i depth_passes_x4(__m128i incoming, __m128i stored) {
  const __m128i bias = _mm_set1_epi32(static_cast<int>(0x80000000u));
  const __m128i a = _mm_xor_si128(incoming, bias), b = _mm_xor_si128(stored, bias);
  const __m128i ones = _mm_set1_epi32(-1);
  if constexpr (kKey == DepthKey::kNever) return _mm_setzero_si128();
  if constexpr (kKey == DepthKey::kLess) return _mm_cmplt_epi32(a, b);
  if constexpr (kKey == DepthKey::kEqual) return _mm_cmpeq_epi32(a, b);
  if constexpr (kKey == DepthKey::kLessEqual) return _mm_xor_si128(_mm_cmpgt_epi32(a, b), ones);
  if constexpr (kKey == DepthKey::kGreater) return _mm_cmpgt_epi32(a, b);
  if constexpr (kKey == DepthKey::kNotEqual) return _mm_xor_si128(_mm_cmpeq_epi32(a, b), ones);
  if constexpr (kKey == DepthKey::kGreaterEqual) return _mm_xor_si128(_mm_cmplt_epi32(a, b), ones);
  return ones;
}

// Four pixels x0 + i … x0 + i + 3 with the plane in double, then float
// clamp, scale and round to nearest even (cvtps2dq) exactly as the scalar
// quantize_depth; tested, written and returned as 4 bits of survivors.
template <DepthKey kKey>
struct DepthQuad {
  __m128d z0, step, index_low, index_high;
  __m128 low, high, scale;
  bool write;

  uint32_t test(uint32_t* row, uint32_t lanes_bits) {
    const __m128d a = _mm_add_pd(z0, _mm_mul_pd(step, index_low));
    const __m128d b = _mm_add_pd(z0, _mm_mul_pd(step, index_high));
    const __m128d four = _mm_set1_pd(4.0);
    index_low = _mm_add_pd(index_low, four);
    index_high = _mm_add_pd(index_high, four);
    if (lanes_bits == 0) return 0;
    const __m128 z = _mm_movelh_ps(_mm_cvtpd_ps(a), _mm_cvtpd_ps(b));
    const __m128 clamped = _mm_min_ps(_mm_max_ps(z, low), high);
    const __m128i incoming = _mm_cvtps_epi32(_mm_mul_ps(clamped, scale));
    const __m128i stored = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row));
    const __m128i lane_bit = _mm_set_epi32(8, 4, 2, 1);
    const __m128i covered = _mm_cmpeq_epi32(
        _mm_and_si128(_mm_set1_epi32(static_cast<int>(lanes_bits)), lane_bit), lane_bit);
    const __m128i pass = _mm_and_si128(depth_passes_x4<kKey>(incoming, stored), covered);
    if (write)
      _mm_storeu_si128(reinterpret_cast<__m128i*>(row),
                       _mm_or_si128(_mm_and_si128(pass, incoming), _mm_andnot_si128(pass, stored)));
    return static_cast<uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(pass)));
  }
};
#endif

// Step 3: tests the pixels in `mask`, writes passing depths, returns the
// survivors.
template <DepthKey kKey>
uint64_t depth_test_span(const SetupTriangle& triangle, const FragmentState& state,
                         DepthTarget& depth, int y, int x0, int count, uint64_t mask) {
  uint32_t* row = depth.values.data() + static_cast<size_t>(y) * static_cast<size_t>(depth.width) +
                  static_cast<size_t>(x0);
  const double z0 = triangle.depth_at(x0, y), z_step = triangle.z_dx;
  uint64_t passed = 0;
  int i = 0;
#if defined(__SSE2__)
  if (state.depth_bits <= 24) {
    DepthQuad<kKey> quad{_mm_set1_pd(z0),
                         _mm_set1_pd(z_step),
                         _mm_set_pd(1.0, 0.0),
                         _mm_set_pd(3.0, 2.0),
                         _mm_set1_ps(std::max(state.depth_min, 0.0f)),
                         _mm_set1_ps(std::min(state.depth_max, 1.0f)),
                         _mm_set1_ps(static_cast<float>((1u << state.depth_bits) - 1u)),
                         state.depth_write};
    for (; i + 4 <= count; i += 4)
      passed |= uint64_t{quad.test(row + i, static_cast<uint32_t>(mask >> i) & 0xFu)} << i;
  }
#endif
  for (; i < count; ++i) {
    if (((mask >> i) & 1u) == 0) continue;
    const auto z = static_cast<float>(z0 + z_step * i);
    const uint32_t value =
        quantize_depth(std::clamp(z, state.depth_min, state.depth_max), state.depth_bits);
    if (!depth_passes<kKey>(value, row[i])) continue;
    passed |= uint64_t{1} << i;
    if (state.depth_write) row[i] = value;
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
