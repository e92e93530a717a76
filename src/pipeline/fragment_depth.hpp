// Stage 8, steps 1–3 (spec §4.1.2–§4.1.6): the stipple and depth tests of a
// span, shared by the fragment stage's span routines (fragment.cpp,
// fragment_phong.cpp).
//
// Consumes: a covered span's mask, the triangle's depth plane, the depth
//   buffer and the draw's FragmentState.
// Produces: the mask of fragments that pass (and the depth written for them).
//
// Internal to src/pipeline: one instantiation per depth function (DepthKey),
// chosen once per draw, SSE2 four pixels at a time where the buffer has at
// most 24 bits, the scalar loop otherwise (same values).
#pragma once

#include <algorithm>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "pipeline/fragment.hpp"

namespace candela::pipeline {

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

// Tests the pixels in `mask`, writes passing depths, returns the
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

inline DepthKey depth_key(raster::DepthFunc func) {
  const auto index = static_cast<uint32_t>(func) - static_cast<uint32_t>(raster::DepthFunc::kNever);
  return index < 8 ? static_cast<DepthKey>(index + 1) : DepthKey::kNever;
}

// Calls make.template operator()<kKey>() for the key's compile-time value:
// the one place a runtime DepthKey becomes a template argument (once per
// draw, when the span routine is chosen).
template <class Make>
auto with_depth_key(DepthKey key, Make&& make) {
  switch (key) {
    case DepthKey::kNoDepthTest:
      break;
    case DepthKey::kNever:
      return make.template operator()<DepthKey::kNever>();
    case DepthKey::kLess:
      return make.template operator()<DepthKey::kLess>();
    case DepthKey::kEqual:
      return make.template operator()<DepthKey::kEqual>();
    case DepthKey::kLessEqual:
      return make.template operator()<DepthKey::kLessEqual>();
    case DepthKey::kGreater:
      return make.template operator()<DepthKey::kGreater>();
    case DepthKey::kNotEqual:
      return make.template operator()<DepthKey::kNotEqual>();
    case DepthKey::kGreaterEqual:
      return make.template operator()<DepthKey::kGreaterEqual>();
    case DepthKey::kAlways:
      return make.template operator()<DepthKey::kAlways>();
  }
  return make.template operator()<DepthKey::kNoDepthTest>();
}

// Steps 1–3 of §4.1 for the span [x0, x0 + count) of row y, shared by every
// span routine: ownership and scissor (the span lies inside state.clip
// already), polygon stipple, then the depth test (which writes the passing
// depths). Returns the fragments that go on to colouring.
template <DepthKey kKey>
uint64_t surviving_fragments(const SetupTriangle& triangle, const FragmentState& state,
                             DepthTarget& depth, int y, int x0, int count) {
  uint64_t mask = count >= kMaxSpanPixels ? ~uint64_t{0} : (uint64_t{1} << count) - 1;
  if (state.stipple && triangle.filled_polygon)
    mask &= stipple_mask(state.stipple_rows, x0, y, count);
  if constexpr (kKey != DepthKey::kNoDepthTest)
    mask = depth_test_span<kKey>(triangle, state, depth, y, x0, count, mask);
  return mask;
}

}  // namespace candela::pipeline
