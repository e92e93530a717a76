#include "pipeline/texture_sample.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::pipeline {
namespace {

// Texel indices beyond this are all equivalent for every wrap mode (the
// largest texture is 16384 wide); clamping first keeps the integer
// conversion defined for huge and infinite coordinates.
constexpr float kIndexLimit = 1 << 24;

// ⌊x⌋ for |x| < 2³¹ by truncation (std::floor is a library call without
// SSE4.1, and these run several times per texel).
int floor_to_int(float x) {
  const auto i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

int floor_index(float u) {
  if (!(u == u)) return 0;  // NaN
  return floor_to_int(std::clamp(u, -kIndexLimit, kIndexLimit));
}

int positive_modulo(int i, int n) {
  const int m = i % n;
  return m < 0 ? m + n : m;
}

// GL 1.4 §3.8.7: mirror(a) = frac(a) when ⌊a⌋ is even, 1 − frac(a) when odd.
float mirror(float s) {
  if (!std::isfinite(s)) return 0.0f;
  const float whole = std::floor(s);
  const float fraction = s - whole;
  const bool odd = std::fmod(std::abs(whole), 2.0f) == 1.0f;
  return odd ? 1.0f - fraction : fraction;
}

// Texel i of a repeating axis of n texels (a mask for powers of two).
[[gnu::always_inline]] inline int repeat_index(int i, int n) {
  return (n & (n - 1)) == 0 ? i & (n - 1) : positive_modulo(i, n);
}

// NEAREST under REPEAT (kRepeat) or CLAMP / CLAMP_TO_EDGE: the texel index
// for coordinate s on an axis of n texels.
template <bool kRepeat>
[[gnu::always_inline]] inline int nearest_index(float s, int n) {
  const int i = floor_index(s * static_cast<float>(n));
  if constexpr (kRepeat)
    return repeat_index(i, n);
  else
    return std::clamp(i, 0, n - 1);
}

// NEAREST, any wrap mode: −1 or n (border) only for CLAMP_TO_BORDER.
int wrap_nearest(TextureWrap wrap, float s, int n) {
  switch (wrap) {
    case TextureWrap::kRepeat:
      return nearest_index<true>(s, n);
    case TextureWrap::kClampToBorder:
      return std::clamp(floor_index(s * static_cast<float>(n)), -1, n);
    case TextureWrap::kMirroredRepeat:
      return nearest_index<false>(mirror(s), n);
    case TextureWrap::kClamp:
    case TextureWrap::kClampToEdge:
      break;
  }
  return nearest_index<false>(s, n);
}

// LINEAR: the two texel indices i0, i1 and the weight α of i1.
struct LinearTaps {
  int i0 = 0, i1 = 0;
  float alpha = 0;
};

// The taps around u − ½ before wrapping: u·256 as an integer, the texel
// in the high bits and the weight in the low 8 (quantised to 1/256, as
// llvmpipe's weights are; the clamp keeps it in 32 bits).
[[gnu::always_inline]] inline LinearTaps taps_around(float u) {
  if (!(u == u)) u = 0.5f;
  constexpr float kLimit = 1 << 22;
  const int fixed = floor_to_int((std::clamp(u, -kLimit, kLimit) - 0.5f) * 256.0f);
  return {fixed >> 8, (fixed >> 8) + 1, static_cast<float>(fixed & 0xFF) * (1.0f / 256.0f)};
}

// LINEAR under REPEAT (kRepeat) or CLAMP_TO_EDGE: both taps inside the axis.
template <bool kRepeat>
[[gnu::always_inline]] inline LinearTaps linear_taps(float s, int n) {
  const auto size = static_cast<float>(n);
  float u = s * size;
  if constexpr (!kRepeat) u = std::clamp(u, 0.5f, size - 0.5f);
  LinearTaps taps = taps_around(u);
  if constexpr (kRepeat) {
    taps.i0 = repeat_index(taps.i0, n);
    taps.i1 = repeat_index(taps.i1, n);
  } else {
    taps.i1 = std::min(taps.i1, n - 1);
  }
  return taps;
}

// LINEAR, any wrap mode: under CLAMP and CLAMP_TO_BORDER a tap may be −1
// or n, the border.
LinearTaps wrap_linear(TextureWrap wrap, float s, int n) {
  const auto size = static_cast<float>(n);
  switch (wrap) {
    case TextureWrap::kRepeat:
      return linear_taps<true>(s, n);
    case TextureWrap::kClampToEdge:
      return linear_taps<false>(s, n);
    case TextureWrap::kMirroredRepeat:
      return linear_taps<false>(mirror(s), n);
    case TextureWrap::kClamp:
      return taps_around(std::clamp(s, 0.0f, 1.0f) * size);
    case TextureWrap::kClampToBorder:
      break;
  }
  return taps_around(std::clamp(s * size, -0.5f, size + 0.5f));
}

// A texel's channels as floats in 0 … 255 (the filters work in texel
// units; the result is scaled to [0, 1] once, at the end).
Vec4 unpack_texel(uint32_t t) {
  return {static_cast<float>(t & 0xFFu), static_cast<float>((t >> 8) & 0xFFu),
          static_cast<float>((t >> 16) & 0xFFu), static_cast<float>(t >> 24)};
}

// Four channels in flight: SSE2 lanes where there are SSE2 (the x86-64
// baseline), a Vec4 otherwise.
#if defined(__SSE2__)
using Lanes = __m128;
Lanes texel_lanes(uint32_t t) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i bytes = _mm_cvtsi32_si128(static_cast<int>(t));
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_unpacklo_epi8(bytes, zero), zero));
}
Lanes to_lanes(Vec4 v) {
  return _mm_setr_ps(v.x, v.y, v.z, v.w);
}
Lanes lerp_lanes(Lanes a, Lanes b, float t) {
  return _mm_add_ps(a, _mm_mul_ps(_mm_sub_ps(b, a), _mm_set1_ps(t)));
}
Lanes scale_lanes(Lanes a, float k) {
  return _mm_mul_ps(a, _mm_set1_ps(k));
}
void store_lanes(Lanes v, float* out) {
  _mm_storeu_ps(out, v);
}
#else
using Lanes = Vec4;
Lanes texel_lanes(uint32_t t) {
  return unpack_texel(t);
}
Lanes to_lanes(Vec4 v) {
  return v;
}
Lanes lerp_lanes(Lanes a, Lanes b, float t) {
  return lerp(a, b, t);
}
Lanes scale_lanes(Lanes a, float k) {
  return a * k;
}
void store_lanes(Lanes v, float* out) {
  out[0] = v.x, out[1] = v.y, out[2] = v.z, out[3] = v.w;
}
#endif

// The border colour as a texel of the base format (§3.8.5: interpreted
// "in a manner consistent with table 3.15", so a luminance texture's
// border is (R, R, R, 1)).
Vec4 border_texel(TextureBaseFormat format, Vec4 c) {
  switch (format) {
    case TextureBaseFormat::kAlpha:
      return {0, 0, 0, c.w};
    case TextureBaseFormat::kLuminance:
      return {c.x, c.x, c.x, 1};
    case TextureBaseFormat::kLuminanceAlpha:
      return {c.x, c.x, c.x, c.w};
    case TextureBaseFormat::kIntensity:
      return {c.x, c.x, c.x, c.x};
    case TextureBaseFormat::kRgb:
      return {c.x, c.y, c.z, 1};
    case TextureBaseFormat::kRgba:
      break;
  }
  return c;
}

// The general filters: any wrap mode, border texels, 1D.
struct LevelSampler {
  const TextureLevel& level;
  bool one_d;
  Vec4 border;  // 0 … 255

  // Texel (i, j), i and j counted from the first texel inside the border.
  Vec4 fetch(int i, int j) const {
    const int b = level.border;
    if (i < -b || i >= level.width + b) return border;
    int row = 0;
    if (!one_d) {
      if (j < -b || j >= level.height + b) return border;
      row = j + b;
    }
    const size_t index =
        static_cast<size_t>(row) * static_cast<size_t>(level.stored_width()) + (i + b);
    return index < level.texels.size() ? unpack_texel(level.texels[index]) : border;
  }

  Vec4 nearest(const TextureSampler& sampler, float s, float t) const {
    const int i = wrap_nearest(sampler.wrap_s, s, level.width);
    const int j = one_d ? 0 : wrap_nearest(sampler.wrap_t, t, level.height);
    return fetch(i, j);
  }

  Vec4 linear(const TextureSampler& sampler, float s, float t) const {
    const LinearTaps x = wrap_linear(sampler.wrap_s, s, level.width);
    if (one_d) return lerp(fetch(x.i0, 0), fetch(x.i1, 0), x.alpha);
    const LinearTaps y = wrap_linear(sampler.wrap_t, t, level.height);
    const Vec4 bottom = lerp(fetch(x.i0, y.i0), fetch(x.i1, y.i0), x.alpha);
    const Vec4 top = lerp(fetch(x.i0, y.i1), fetch(x.i1, y.i1), x.alpha);
    return lerp(bottom, top, y.alpha);
  }
};

// The filters of a 3D level (§3.8.8): NEAREST the texel (⌊u⌋, ⌊v⌋, ⌊w⌋),
// LINEAR the 2×2×2 texels around (u − ½, v − ½, w − ½), any wrap mode on
// each of s, t, r, border texels included.
struct VolumeSampler {
  const TextureLevel& level;
  Vec4 border;  // 0 … 255

  // Texel (i, j, k), each counted from the first texel inside the border.
  Vec4 fetch(int i, int j, int k) const {
    const int b = level.border;
    if (i < -b || i >= level.width + b || j < -b || j >= level.height + b || k < -b ||
        k >= level.depth + b)
      return border;
    const auto row_texels = static_cast<size_t>(level.stored_width());
    const auto image_texels = row_texels * static_cast<size_t>(level.height + 2 * b);
    const size_t index = static_cast<size_t>(k + b) * image_texels +
                         static_cast<size_t>(j + b) * row_texels + static_cast<size_t>(i + b);
    return index < level.texels.size() ? unpack_texel(level.texels[index]) : border;
  }

  Vec4 nearest(const TextureSampler& sampler, float s, float t, float r) const {
    return fetch(wrap_nearest(sampler.wrap_s, s, level.width),
                 wrap_nearest(sampler.wrap_t, t, level.height),
                 wrap_nearest(sampler.wrap_r, r, level.depth));
  }

  // Equation 3.21 extended by γ: two bilinear images blended along r.
  Vec4 linear(const TextureSampler& sampler, float s, float t, float r) const {
    const LinearTaps x = wrap_linear(sampler.wrap_s, s, level.width);
    const LinearTaps y = wrap_linear(sampler.wrap_t, t, level.height);
    const LinearTaps z = wrap_linear(sampler.wrap_r, r, level.depth);
    auto bilinear = [&](int k) {
      const Vec4 bottom = lerp(fetch(x.i0, y.i0, k), fetch(x.i1, y.i0, k), x.alpha);
      const Vec4 top = lerp(fetch(x.i0, y.i1, k), fetch(x.i1, y.i1, k), x.alpha);
      return lerp(bottom, top, y.alpha);
    };
    return lerp(bilinear(z.i0), bilinear(z.i1), z.alpha);
  }
};

// The filters of one level, as policies the span sampler inlines
// (kThreeD: they read r): the general ones (any wrap mode, border
// texels, 1D) …
struct GeneralFilters {
  static constexpr bool kThreeD = false;
  static Lanes nearest(const PreparedTexture& p, const TextureLevel& level, float s, float t,
                       float) {
    return to_lanes(LevelSampler{level, p.one_d, p.border}.nearest(p.sampler, s, t));
  }
  static Lanes linear(const PreparedTexture& p, const TextureLevel& level, float s, float t,
                      float) {
    return to_lanes(LevelSampler{level, p.one_d, p.border}.linear(p.sampler, s, t));
  }
};

// … the 3D ones …
struct VolumeFilters {
  static constexpr bool kThreeD = true;
  static Lanes nearest(const PreparedTexture& p, const TextureLevel& level, float s, float t,
                       float r) {
    return to_lanes(VolumeSampler{level, p.border}.nearest(p.sampler, s, t, r));
  }
  static Lanes linear(const PreparedTexture& p, const TextureLevel& level, float s, float t,
                      float r) {
    return to_lanes(VolumeSampler{level, p.border}.linear(p.sampler, s, t, r));
  }
};

// … and the fast ones: 2D, no border, each axis REPEAT (kRepeat) or
// CLAMP_TO_EDGE, so every tap is inside the image (the taps of
// nearest_index and linear_taps, which the general filters use too).
template <bool kRepeatS, bool kRepeatT>
struct FastFilters {
  static constexpr bool kThreeD = false;
  [[gnu::always_inline]] static Lanes nearest(const PreparedTexture&, const TextureLevel& level,
                                              float s, float t, float) {
    const int i = nearest_index<kRepeatS>(s, level.width);
    const int j = nearest_index<kRepeatT>(t, level.height);
    return texel_lanes(level.texels[static_cast<size_t>(j) * static_cast<size_t>(level.width) +
                                    static_cast<size_t>(i)]);
  }
  // LevelSampler::linear's three lerps, a + (b − a)·t.
  [[gnu::always_inline]] static Lanes linear(const PreparedTexture&, const TextureLevel& level,
                                             float s, float t, float) {
    const LinearTaps x = linear_taps<kRepeatS>(s, level.width);
    const LinearTaps y = linear_taps<kRepeatT>(t, level.height);
    const uint32_t* row0 = level.texels.data() + static_cast<size_t>(y.i0) * level.width;
    const uint32_t* row1 = level.texels.data() + static_cast<size_t>(y.i1) * level.width;
    const Lanes bottom = lerp_lanes(texel_lanes(row0[x.i0]), texel_lanes(row0[x.i1]), x.alpha);
    const Lanes top = lerp_lanes(texel_lanes(row1[x.i0]), texel_lanes(row1[x.i1]), x.alpha);
    return lerp_lanes(bottom, top, y.alpha);
  }
};

// log2 x as llvmpipe's sampler takes it (lp_build_fast_log2): the exponent
// plus the mantissa's fraction, exact at powers of two and linear between
// them. An OSMesa probe of LINEAR-blended mipmaps at 1.5, 2.5, 3 and 3.5
// texels per pixel (any rotation) gives blends of 143, 183, 112 and 60 out
// of 255: 0.5 · fast_log2(ρ²) predicts all four, the exact log2 none. The
// spec lets λ be approximated (§3.8.8). Zero (a constant coordinate) and
// NaN give a very negative λ: magnification.
float fast_log2(float x) {
  if (!(x > 0.0f)) return -1000.0f;
  if (!(x <= std::numeric_limits<float>::max())) return 1000.0f;
  uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof x);
  const int exponent = static_cast<int>((bits >> 23) & 0xFFu) - 127;
  const uint32_t mantissa_bits = (bits & 0x7FFFFFu) | 0x3F800000u;  // 1.m
  float mantissa = 0;
  std::memcpy(&mantissa, &mantissa_bits, sizeof mantissa);
  return static_cast<float>(exponent) + (mantissa - 1.0f);
}

bool is_mipmap_filter(TextureFilter f) {
  return f != TextureFilter::kNearest && f != TextureFilter::kLinear;
}

}  // namespace

bool texture_needs_lod(const TextureSampler& sampler) {
  return sampler.min_filter != sampler.mag_filter || is_mipmap_filter(sampler.min_filter);
}

float texture_lod(const TextureImage& image, const TextureSampler& sampler, float ds_dx,
                  float dt_dx, float ds_dy, float dt_dy, float dr_dx, float dr_dy) {
  const auto base = static_cast<size_t>(sampler.base_level);
  if (base >= image.levels.size()) return 0.0f;
  const TextureLevel& level = image.levels[base];
  const auto w = static_cast<float>(level.width);
  const float h = image.target == TextureTarget::k1d ? 0.0f : static_cast<float>(level.height);
  // §3.8.8 equation 3.17 with its third term: the 3D scale factor.
  const float d = image.target == TextureTarget::k3d ? static_cast<float>(level.depth) : 0.0f;
  const float du_dx = ds_dx * w, dv_dx = dt_dx * h, du_dy = ds_dy * w, dv_dy = dt_dy * h;
  const float dw_dx = dr_dx * d, dw_dy = dr_dy * d;
  const float rho_squared = std::max(du_dx * du_dx + dv_dx * dv_dx + dw_dx * dw_dx,
                                     du_dy * du_dy + dv_dy * dv_dy + dw_dy * dw_dy);
  return 0.5f * fast_log2(rho_squared);  // log2 √x
}

namespace {

// One fragment: λ decides magnification or minification and the levels
// (equations 3.22–3.23), F filters them.
template <class F>
[[gnu::always_inline]] inline Lanes filter_fragment(const PreparedTexture& p, float s, float t,
                                                    float r, float lod) {
  const TextureSampler& sampler = p.sampler;
  const TextureLevel* levels = p.levels->data();
  auto filter = [&](int d, bool linear) __attribute__((always_inline)) {
    const TextureLevel& level = levels[std::clamp(d, p.base, p.last)];
    return linear ? F::linear(p, level, s, t, r) : F::nearest(p, level, s, t, r);
  };
  constexpr float kInverse255 = 1.0f / 255.0f;
  float lambda = lod + sampler.lod_bias;
  lambda = lambda > sampler.min_lod ? (lambda < sampler.max_lod ? lambda : sampler.max_lod)
                                    : sampler.min_lod;  // NaN → min_lod
  const TextureFilter min = sampler.min_filter;
  if (lambda <= p.mag_threshold)
    return scale_lanes(filter(p.base, sampler.mag_filter == TextureFilter::kLinear), kInverse255);
  switch (min) {
    case TextureFilter::kNearest:
    case TextureFilter::kLinear:
      return scale_lanes(filter(p.base, min == TextureFilter::kLinear), kInverse255);
    case TextureFilter::kNearestMipmapNearest:
    case TextureFilter::kLinearMipmapNearest: {
      // d = base + ⌈λ + ½⌉ − 1, with ⌈x⌉ = −⌊−x⌋.
      const int d =
          lambda <= 0.5f ? p.base : p.base - floor_to_int(-(std::min(lambda, 64.0f) + 0.5f)) - 1;
      return scale_lanes(filter(d, min == TextureFilter::kLinearMipmapNearest), kInverse255);
    }
    case TextureFilter::kNearestMipmapLinear:
    case TextureFilter::kLinearMipmapLinear:
      break;
  }
  const bool linear = min == TextureFilter::kLinearMipmapLinear;
  const float clamped = std::min(lambda, 64.0f);
  const int whole = floor_to_int(clamped);
  const int d1 = p.base + whole;
  if (d1 >= p.last) return scale_lanes(filter(p.last, linear), kInverse255);
  const float fraction =
      static_cast<float>(floor_to_int((clamped - static_cast<float>(whole)) * 256.0f)) *
      (1.0f / 256.0f);
  return scale_lanes(lerp_lanes(filter(d1, linear), filter(d1 + 1, linear), fraction), kInverse255);
}

template <class F>
void sample_span_with(const PreparedTexture& p, const float* s, const float* t, const float* r,
                      const float* lod, uint64_t mask, float* out) {
  for (; mask != 0; mask &= mask - 1) {
    const int i = std::countr_zero(mask);
    float r_i = 0.0f;
    if constexpr (F::kThreeD) r_i = r[i];
    store_lanes(filter_fragment<F>(p, s[i], t[i], r_i, lod[i]), out + 4 * i);
  }
}

SpanSampler fast_span_sampler(bool repeat_s, bool repeat_t) {
  if (repeat_s)
    return repeat_t ? sample_span_with<FastFilters<true, true>>
                    : sample_span_with<FastFilters<true, false>>;
  return repeat_t ? sample_span_with<FastFilters<false, true>>
                  : sample_span_with<FastFilters<false, false>>;
}

// No level to sample (an incomplete texture reaching the pipeline).
void sample_span_empty(const PreparedTexture&, const float*, const float*, const float*,
                       const float*, uint64_t mask, float* out) {
  for (; mask != 0; mask &= mask - 1) {
    float* texel = out + 4 * std::countr_zero(mask);
    texel[0] = texel[1] = texel[2] = 0.0f;
    texel[3] = 1.0f;
  }
}

}  // namespace

namespace {

PreparedTexture prepare_levels(const TextureImage& image, const std::vector<TextureLevel>& levels,
                               const TextureSampler& sampler) {
  PreparedTexture p;
  p.image = &image;
  p.levels = &levels;
  p.sampler = sampler;
  p.last = std::min(sampler.max_level, static_cast<int>(levels.size()) - 1);
  p.base = std::clamp(sampler.base_level, 0, std::max(p.last, 0));
  p.one_d = image.target == TextureTarget::k1d;
  p.three_d = image.target == TextureTarget::k3d;
  p.border = border_texel(image.format, sampler.border_color) * 255.0f;
  const TextureFilter min = sampler.min_filter;
  p.mag_threshold = sampler.mag_filter == TextureFilter::kLinear &&
                            (min == TextureFilter::kNearestMipmapNearest ||
                             min == TextureFilter::kNearestMipmapLinear)
                        ? 0.5f
                        : 0.0f;
  if (p.last < 0) {
    p.sample_span = sample_span_empty;
    return p;
  }
  if (p.three_d) {
    p.sample_span = sample_span_with<VolumeFilters>;
    return p;
  }
  bool fast = !p.one_d;
  for (int d = p.base; fast && d <= p.last; ++d) {
    const TextureLevel& level = levels[static_cast<size_t>(d)];
    fast = level.border == 0 && level.width > 0 && level.height > 0 &&
           level.texels.size() >= static_cast<size_t>(level.width) * level.height;
  }
  auto simple = [](TextureWrap w) {
    return w == TextureWrap::kRepeat || w == TextureWrap::kClampToEdge;
  };
  if (fast && simple(sampler.wrap_s) && simple(sampler.wrap_t))
    p.sample_span = fast_span_sampler(sampler.wrap_s == TextureWrap::kRepeat,
                                      sampler.wrap_t == TextureWrap::kRepeat);
  else
    p.sample_span = sample_span_with<GeneralFilters>;
  return p;
}

}  // namespace

PreparedTexture prepare_texture(const TextureImage& image, const TextureSampler& sampler) {
  return prepare_levels(image, image.levels, sampler);
}

PreparedTexture prepare_cube_face(const TextureImage& image, const TextureSampler& sampler,
                                  int face) {
  TextureSampler face_sampler = sampler;
  face_sampler.wrap_s = face_sampler.wrap_t = TextureWrap::kClampToEdge;
  return prepare_levels(image, image.face_levels(face), face_sampler);
}

Vec4 sample_texture(const TextureImage& image, const TextureSampler& sampler, float s, float t,
                    float lod, float r) {
  const PreparedTexture p = prepare_texture(image, sampler);
  float out[4];
  p.sample_span(p, &s, &t, &r, &lod, 1, out);
  return {out[0], out[1], out[2], out[3]};
}

}  // namespace candela::pipeline
