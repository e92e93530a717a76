#include "pipeline/texture_sample.hpp"

#include <algorithm>
#include <cmath>

namespace candela::pipeline {
namespace {

// Texel indices beyond this are all equivalent for every wrap mode (the
// largest texture is 16384 wide); clamping first keeps the integer
// conversion defined for huge and infinite coordinates.
constexpr float kIndexLimit = 1 << 24;

int floor_index(float u) {
  if (!(u == u)) return 0;  // NaN
  return static_cast<int>(std::floor(std::clamp(u, -kIndexLimit, kIndexLimit)));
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

// NEAREST: the texel index for coordinate s on an axis of n texels; −1 or
// n (border) only for CLAMP_TO_BORDER.
int wrap_nearest(TextureWrap wrap, float s, int n) {
  const auto size = static_cast<float>(n);
  switch (wrap) {
    case TextureWrap::kRepeat:
      return positive_modulo(floor_index(s * size), n);
    case TextureWrap::kClampToBorder:
      return std::clamp(floor_index(s * size), -1, n);
    case TextureWrap::kMirroredRepeat:
      return std::clamp(floor_index(mirror(s) * size), 0, n - 1);
    case TextureWrap::kClamp:
    case TextureWrap::kClampToEdge:
      break;
  }
  return std::clamp(floor_index(s * size), 0, n - 1);
}

// LINEAR: the two texel indices i0, i1 and the weight α of i1, from
// u = s·n − ½ with its fraction quantised to 1/256.
struct LinearTaps {
  int i0 = 0, i1 = 0;
  float alpha = 0;
};

LinearTaps wrap_linear(TextureWrap wrap, float s, int n) {
  const auto size = static_cast<float>(n);
  float u = s * size;
  switch (wrap) {
    case TextureWrap::kClamp:
      u = std::clamp(s, 0.0f, 1.0f) * size;
      break;
    case TextureWrap::kClampToEdge:
      u = std::clamp(u, 0.5f, size - 0.5f);
      break;
    case TextureWrap::kClampToBorder:
      u = std::clamp(u, -0.5f, size + 0.5f);
      break;
    case TextureWrap::kMirroredRepeat:
      u = std::clamp(mirror(s) * size, 0.5f, size - 0.5f);
      break;
    case TextureWrap::kRepeat:
      break;
  }
  if (!(u == u)) u = 0.5f;
  u = std::clamp(u, -kIndexLimit, kIndexLimit) - 0.5f;
  const float whole = std::floor(u);
  LinearTaps taps;
  taps.i0 = static_cast<int>(whole);
  taps.alpha = std::floor((u - whole) * 256.0f) * (1.0f / 256.0f);
  taps.i1 = taps.i0 + 1;
  if (wrap == TextureWrap::kRepeat) {
    taps.i0 = positive_modulo(taps.i0, n);
    taps.i1 = positive_modulo(taps.i1, n);
  } else if (wrap == TextureWrap::kClampToEdge || wrap == TextureWrap::kMirroredRepeat) {
    taps.i1 = std::min(taps.i1, n - 1);
  }
  return taps;
}

Vec4 unpack_texel(uint32_t t) {
  constexpr float k = 1.0f / 255.0f;
  return {static_cast<float>(t & 0xFFu) * k, static_cast<float>((t >> 8) & 0xFFu) * k,
          static_cast<float>((t >> 16) & 0xFFu) * k, static_cast<float>(t >> 24) * k};
}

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

struct LevelSampler {
  const TextureLevel& level;
  bool one_d;
  Vec4 border;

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

  Vec4 filter(const TextureSampler& sampler, bool linear_filter, float s, float t) const {
    return linear_filter ? linear(sampler, s, t) : nearest(sampler, s, t);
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
  if (std::isinf(x)) return 1000.0f;
  int exponent = 0;
  const float mantissa = std::frexp(x, &exponent);  // x = mantissa · 2^exponent, mantissa ∈ [½, 1)
  return static_cast<float>(exponent - 1) + (2.0f * mantissa - 1.0f);
}

bool is_mipmap_filter(TextureFilter f) {
  return f != TextureFilter::kNearest && f != TextureFilter::kLinear;
}

}  // namespace

bool texture_needs_lod(const TextureSampler& sampler) {
  return sampler.min_filter != sampler.mag_filter || is_mipmap_filter(sampler.min_filter);
}

float texture_lod(const TextureImage& image, const TextureSampler& sampler, float ds_dx,
                  float dt_dx, float ds_dy, float dt_dy) {
  const auto base = static_cast<size_t>(sampler.base_level);
  if (base >= image.levels.size()) return 0.0f;
  const TextureLevel& level = image.levels[base];
  const auto w = static_cast<float>(level.width);
  const float h = image.target == TextureTarget::k1d ? 0.0f : static_cast<float>(level.height);
  const float du_dx = ds_dx * w, dv_dx = dt_dx * h, du_dy = ds_dy * w, dv_dy = dt_dy * h;
  const float rho_squared = std::max(du_dx * du_dx + dv_dx * dv_dx, du_dy * du_dy + dv_dy * dv_dy);
  return 0.5f * fast_log2(rho_squared);  // log2 √x
}

Vec4 sample_texture(const TextureImage& image, const TextureSampler& sampler, float s, float t,
                    float lod) {
  const int last = std::min(sampler.max_level, static_cast<int>(image.levels.size()) - 1);
  const int base = std::clamp(sampler.base_level, 0, std::max(last, 0));
  if (last < 0) return {0, 0, 0, 1};
  const bool one_d = image.target == TextureTarget::k1d;
  const Vec4 border = border_texel(image.format, sampler.border_color);
  auto level_sampler = [&](int d) {
    return LevelSampler{image.levels[static_cast<size_t>(std::clamp(d, base, last))], one_d,
                        border};
  };
  float lambda = lod + sampler.lod_bias;
  lambda = lambda > sampler.min_lod ? (lambda < sampler.max_lod ? lambda : sampler.max_lod)
                                    : sampler.min_lod;  // NaN → min_lod
  const TextureFilter min = sampler.min_filter;
  const bool nearest_mipmap_mag =
      sampler.mag_filter == TextureFilter::kLinear &&
      (min == TextureFilter::kNearestMipmapNearest || min == TextureFilter::kNearestMipmapLinear);
  const float c = nearest_mipmap_mag ? 0.5f : 0.0f;
  if (lambda <= c)
    return level_sampler(base).filter(sampler, sampler.mag_filter == TextureFilter::kLinear, s, t);
  switch (min) {
    case TextureFilter::kNearest:
    case TextureFilter::kLinear:
      return level_sampler(base).filter(sampler, min == TextureFilter::kLinear, s, t);
    case TextureFilter::kNearestMipmapNearest:
    case TextureFilter::kLinearMipmapNearest: {
      const int d = lambda <= 0.5f
                        ? base
                        : base + static_cast<int>(std::ceil(std::min(lambda, 64.0f) + 0.5f)) - 1;
      return level_sampler(d).filter(sampler, min == TextureFilter::kLinearMipmapNearest, s, t);
    }
    case TextureFilter::kNearestMipmapLinear:
    case TextureFilter::kLinearMipmapLinear:
      break;
  }
  const bool linear = min == TextureFilter::kLinearMipmapLinear;
  const float clamped = std::min(lambda, 64.0f);
  const float whole = std::floor(clamped);
  const int d1 = base + static_cast<int>(whole);
  if (d1 >= last) return level_sampler(last).filter(sampler, linear, s, t);
  const float fraction = std::floor((clamped - whole) * 256.0f) * (1.0f / 256.0f);
  const Vec4 a = level_sampler(d1).filter(sampler, linear, s, t);
  const Vec4 b = level_sampler(d1 + 1).filter(sampler, linear, s, t);
  return lerp(a, b, fraction);
}

}  // namespace candela::pipeline
