#include "pipeline/fragment_ops.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "pipeline/fragment_display.hpp"
#include "pipeline/multisample.hpp"

namespace candela::pipeline {
namespace {

// The comparison of glAlphaFunc, glStencilFunc (and glDepthFunc), incoming
// value on the left.
template <class T>
bool compare(raster::DepthFunc func, T incoming, T stored) {
  switch (func) {
    case raster::DepthFunc::kNever:
      return false;
    case raster::DepthFunc::kLess:
      return incoming < stored;
    case raster::DepthFunc::kEqual:
      return incoming == stored;
    case raster::DepthFunc::kLessEqual:
      return incoming <= stored;
    case raster::DepthFunc::kGreater:
      return incoming > stored;
    case raster::DepthFunc::kNotEqual:
      return incoming != stored;
    case raster::DepthFunc::kGreaterEqual:
      return incoming >= stored;
    case raster::DepthFunc::kAlways:
      break;
  }
  return true;
}

// Calls visit(i) for every set bit i of `mask`, lowest first.
template <class Visit>
void for_each_fragment(uint64_t mask, Visit&& visit) {
  while (mask) {
    visit(std::countr_zero(mask));
    mask &= mask - 1;
  }
}

uint8_t stencil_action(StencilOp op, uint8_t value, uint8_t reference) {
  switch (op) {
    case StencilOp::kKeep:
      return value;
    case StencilOp::kZero:
      return 0;
    case StencilOp::kReplace:
      return reference;
    case StencilOp::kIncr:
      return value == 255 ? value : static_cast<uint8_t>(value + 1);
    case StencilOp::kDecr:
      return value == 0 ? value : static_cast<uint8_t>(value - 1);
    case StencilOp::kInvert:
      return static_cast<uint8_t>(~value);
    case StencilOp::kIncrWrap:
      return static_cast<uint8_t>(value + 1);
    case StencilOp::kDecrWrap:
      return static_cast<uint8_t>(value - 1);
  }
  return value;
}

// The action on the fragments of `mask`, through the write mask.
void apply_stencil_action(StencilOp op, const StencilTest& test, uint8_t reference, uint8_t* row,
                          uint64_t mask) {
  if (op == StencilOp::kKeep || mask == 0) return;
  const auto write = static_cast<uint8_t>(test.write_mask);
  for_each_fragment(mask, [&](int i) {
    const uint8_t next = stencil_action(op, row[i], reference);
    row[i] = static_cast<uint8_t>((row[i] & ~write) | (next & write));
  });
}

// One blend factor for one channel (table 4.2): `channel` 0–2 colour, 3 alpha.
template <class T>
struct BlendInputs {
  T src[4], dst[4], constant[4];
  T one;
};

template <class T>
T blend_factor(BlendFactor factor, const BlendInputs<T>& in, int channel) {
  const T one = in.one;
  switch (factor) {
    case BlendFactor::kZero:
      return 0;
    case BlendFactor::kOne:
      return one;
    case BlendFactor::kSrcColor:
      return in.src[channel];
    case BlendFactor::kOneMinusSrcColor:
      return one - in.src[channel];
    case BlendFactor::kDstColor:
      return in.dst[channel];
    case BlendFactor::kOneMinusDstColor:
      return one - in.dst[channel];
    case BlendFactor::kSrcAlpha:
      return in.src[3];
    case BlendFactor::kOneMinusSrcAlpha:
      return one - in.src[3];
    case BlendFactor::kDstAlpha:
      return in.dst[3];
    case BlendFactor::kOneMinusDstAlpha:
      return one - in.dst[3];
    case BlendFactor::kConstantColor:
      return in.constant[channel];
    case BlendFactor::kOneMinusConstantColor:
      return one - in.constant[channel];
    case BlendFactor::kConstantAlpha:
      return in.constant[3];
    case BlendFactor::kOneMinusConstantAlpha:
      return one - in.constant[3];
    case BlendFactor::kSrcAlphaSaturate:
      return channel == 3 ? one : std::min<T>(in.src[3], one - in.dst[3]);
  }
  return 0;
}

// The blend equation of one channel; `multiply` is the product of the
// arithmetic (exact in float, rounded x·y/255 in 8 bits), `top` the
// saturation limit.
template <class T, class Multiply>
T blend_channel(BlendEquation equation, T s, T fs, T d, T fd, T top, Multiply multiply) {
  switch (equation) {
    case BlendEquation::kMin:
      return std::min(s, d);
    case BlendEquation::kMax:
      return std::max(s, d);
    case BlendEquation::kAdd:
      return std::min<T>(multiply(s, fs) + multiply(d, fd), top);
    case BlendEquation::kSubtract: {
      const T a = multiply(s, fs), b = multiply(d, fd);
      return a > b ? a - b : 0;
    }
    case BlendEquation::kReverseSubtract: {
      const T a = multiply(s, fs), b = multiply(d, fd);
      return b > a ? b - a : 0;
    }
  }
  return s;
}

template <class T, class Multiply>
void blend_pixel(const Blend& blend, const BlendInputs<T>& in, T top, Multiply multiply,
                 T (&out)[4]) {
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const BlendFactor src_factor = alpha ? blend.src_alpha : blend.src_rgb;
    const BlendFactor dst_factor = alpha ? blend.dst_alpha : blend.dst_rgb;
    out[c] = blend_channel(alpha ? blend.equation_alpha : blend.equation_rgb, in.src[c],
                           blend_factor(src_factor, in, c), in.dst[c],
                           blend_factor(dst_factor, in, c), top, multiply);
  }
}

void blend_span_unorm8(const Blend& blend, const ColorTarget& target, int y, int x0, uint64_t mask,
                       SpanColors& colors) {
  BlendInputs<uint32_t> in{};
  in.one = 255;
  for (int c = 0; c < 4; ++c) in.constant[c] = float_to_unorm(blend.color[c], 8);
  const auto multiply = [](uint32_t a, uint32_t b) { return multiply_unorm8(a, b); };
  constexpr float kInverse255 = 1.0f / 255.0f;
  for_each_fragment(mask, [&](int i) {
    const auto p = static_cast<size_t>(i);
    const std::array<uint8_t, 4> d = read_unorm8(target, x0 + i, y);
    const float src[4] = {colors.r[p], colors.g[p], colors.b[p], colors.a[p]};
    for (int c = 0; c < 4; ++c) {
      in.src[c] = float_to_unorm(src[c], 8);
      in.dst[c] = d[static_cast<size_t>(c)];
    }
    uint32_t out[4];
    blend_pixel(blend, in, 255u, multiply, out);
    colors.r[p] = static_cast<float>(out[0]) * kInverse255;
    colors.g[p] = static_cast<float>(out[1]) * kInverse255;
    colors.b[p] = static_cast<float>(out[2]) * kInverse255;
    colors.a[p] = static_cast<float>(out[3]) * kInverse255;
  });
}

// In float. `decode_srgb`: the destination holds sRGB-encoded colours
// (GL_FRAMEBUFFER_SRGB): blended in linear after decoding its R, G and B,
// as llvmpipe blends sRGB buffers (and as EXT_framebuffer_sRGB asks).
void blend_span_float(const Blend& blend, const ColorTarget& target, int y, int x0, uint64_t mask,
                      SpanColors& colors, bool decode_srgb = false) {
  const bool unclamped = is_float_format(target.format);
  const float top = unclamped ? INFINITY : 1.0f;
  BlendInputs<float> in{};
  in.one = 1.0f;
  for (int c = 0; c < 4; ++c) in.constant[c] = blend.color[c];
  const auto multiply = [](float a, float b) { return a * b; };
  for_each_fragment(mask, [&](int i) {
    const auto p = static_cast<size_t>(i);
    Vec4 d = read_color(target, x0 + i, y);
    if (decode_srgb) d = decode_srgb_color(d);
    const float src[4] = {colors.r[p], colors.g[p], colors.b[p], colors.a[p]};
    for (int c = 0; c < 4; ++c) {
      in.src[c] = unclamped ? src[c] : std::clamp(src[c], 0.0f, 1.0f);
      in.dst[c] = d[c];
    }
    float out[4];
    blend_pixel(blend, in, top, multiply, out);
    colors.r[p] = out[0];
    colors.g[p] = out[1];
    colors.b[p] = out[2];
    colors.a[p] = out[3];
  });
}

// §4.1.3 on the fragments of `mask` for sample s: alpha to coverage drops
// the fragments whose alpha does not reach the sample, alpha to one sets
// the alpha of the rest to 1.
uint64_t multisample_alpha_span(const FragmentState& state, int s, uint64_t mask,
                                SpanColors& colors) {
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const auto i = static_cast<size_t>(std::countr_zero(bits));
    if (state.alpha_to_coverage && !alpha_covers_sample(colors.a[i], s, state.samples))
      mask &= ~(uint64_t{1} << i);
    else if (state.alpha_to_one)
      colors.a[i] = 1.0f;
  }
  return mask;
}

}  // namespace

void fog_span(const SetupTriangle& triangle, const Fog& fog, int y, int x0, uint64_t mask,
              SpanColors& colors) {
  // (end − c) / (end − start) as c·scale + bias, Mesa's fog parameters.
  // With start = end (where the spec's f is undefined) IEEE arithmetic
  // gives ∞ − ∞ = NaN for c > 0, hence f = 0, full fog: what Mesa draws.
  const float range = fog.end - fog.start;
  const float scale = -1.0f / range;
  const float bias = fog.end / range;
  constexpr float kLog2E = 1.44269504f;  // exp(x) = 2^(x·log2 e)
  const float exp_scale = fog.density * kLog2E;
  const float exp2_scale = fog.density * 1.20112241f;  // sqrt(log2 e)
  for_each_fragment(mask, [&](int i) {
    const float c = triangle.fog_over_w.at(x0 + i, y) / triangle.inverse_w.at(x0 + i, y);
    float f;
    switch (fog.mode) {
      case FogMode::kLinear:
        f = c * scale + bias;
        break;
      case FogMode::kExp:
        f = std::exp2(-(c * exp_scale));
        break;
      default: {
        const float t = c * exp2_scale;
        f = std::exp2(-(t * t));
        break;
      }
    }
    f = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;  // NaN → 0: all fog
    const auto p = static_cast<size_t>(i);
    // The colour sum's result is clamped to [0, 1] before fog (§3.9); an
    // untextured sum reaches here unclamped (vertex_stage.cpp store_lit).
    // Mesa 22.3 fogs the unclamped sum (probed: secondary_color.c).
    colors.r[p] = fog.color.x + f * (std::min(colors.r[p], 1.0f) - fog.color.x);
    colors.g[p] = fog.color.y + f * (std::min(colors.g[p], 1.0f) - fog.color.y);
    colors.b[p] = fog.color.z + f * (std::min(colors.b[p], 1.0f) - fog.color.z);
  });
}

uint64_t alpha_test_span(const AlphaTest& test, bool unorm8, const SpanColors& colors,
                         uint64_t mask) {
  uint64_t passed = 0;
  const uint32_t reference8 = float_to_unorm(test.reference, 8);
  for_each_fragment(mask, [&](int i) {
    const float alpha = colors.a[static_cast<size_t>(i)];
    const bool pass = unorm8 ? compare(test.func, float_to_unorm(alpha, 8), reference8)
                             : compare(test.func, alpha, test.reference);
    if (pass) passed |= uint64_t{1} << i;
  });
  return passed;
}

uint64_t stencil_and_depth_span(const SetupTriangle& triangle, const FragmentState& state,
                                Framebuffer& framebuffer, int y, int x0, int count, uint64_t mask) {
  const auto depth_test = [&](uint64_t fragments) {
    return state.depth_span && fragments
               ? state.depth_span(triangle, state, framebuffer.depth, y, x0, count, fragments)
               : fragments;
  };
  const StencilTest& test = state.stencil;
  StencilTarget& stencil = framebuffer.stencil;
  if (!test.enabled || stencil.bits == 0 || stencil.values.empty()) return depth_test(mask);
  uint8_t* row = stencil.values.data() + static_cast<size_t>(y) * stencil.width + x0;
  const auto reference = static_cast<uint8_t>(std::clamp(test.reference, 0, 255));
  const uint32_t masked_reference = reference & test.value_mask;
  uint64_t passed = 0;
  for_each_fragment(mask, [&](int i) {
    if (compare(test.func, masked_reference, row[i] & test.value_mask)) passed |= uint64_t{1} << i;
  });
  apply_stencil_action(test.fail, test, reference, row, mask & ~passed);
  const uint64_t depth_passed = depth_test(passed);
  apply_stencil_action(test.depth_fail, test, reference, row, passed & ~depth_passed);
  apply_stencil_action(test.depth_pass, test, reference, row, depth_passed);
  return depth_passed;
}

void blend_span(const Blend& blend, const ColorTarget& target, int y, int x0, uint64_t mask,
                SpanColors& colors, bool srgb) {
  if (srgb)
    blend_span_float(blend, target, y, x0, mask, colors, /*decode_srgb=*/true);
  else if (is_unorm8_format(target.format))
    blend_span_unorm8(blend, target, y, x0, mask, colors);
  else
    blend_span_float(blend, target, y, x0, mask, colors);
}

void logic_op_span(uint8_t op, const ColorTarget& target, int y, int x0, uint64_t mask,
                   SpanColors& colors) {
  if (is_float_format(target.format)) return;  // logic ops apply to fixed-point buffers only
  const std::array<int, 4> bits = color_channel_bits(target.format);
  const bool unorm8 = is_unorm8_format(target.format);
  for_each_fragment(mask, [&](int i) {
    const auto p = static_cast<size_t>(i);
    float* channels[4] = {&colors.r[p], &colors.g[p], &colors.b[p], &colors.a[p]};
    const std::array<uint8_t, 4> d8 =
        unorm8 ? read_unorm8(target, x0 + i, y) : std::array<uint8_t, 4>{};
    const Vec4 d = unorm8 ? Vec4{} : read_color(target, x0 + i, y);
    for (int c = 0; c < 4; ++c) {
      const int n = bits[static_cast<size_t>(c)] > 0 ? bits[static_cast<size_t>(c)] : 8;
      const uint32_t top = (1u << n) - 1u;
      const uint32_t s = float_to_unorm(*channels[c], n);
      const uint32_t dst =
          unorm8 ? d8[static_cast<size_t>(c)]
                 : static_cast<uint32_t>(std::lround(std::clamp(d[c], 0.0f, 1.0f) * top));
      *channels[c] = static_cast<float>(apply_logic_op(op, s, dst) & top) / static_cast<float>(top);
    }
  });
}

void image_span(const SetupTriangle& triangle, const PixelImage& image, const FragmentState& state,
                Framebuffer& framebuffer, int y, int x0, int x1) {
  const int row_index = y - image.y0;
  if (row_index < 0 || row_index >= static_cast<int>(image.rows.size())) return;
  const int32_t row = image.rows[static_cast<size_t>(row_index)];
  if (row < 0) return;
  const int count = x1 - x0;
  SpanColors colors;
  uint64_t mask = 0;
  const Vec4* pixels = image.colors + static_cast<size_t>(row) * static_cast<size_t>(image.width);
  for (int i = 0; i < count; ++i) {
    const int k = x0 + i - image.x0;
    const int32_t column = k >= 0 && k < static_cast<int>(image.columns.size())
                               ? image.columns[static_cast<size_t>(k)]
                               : -1;
    const auto p = static_cast<size_t>(i);
    if (column < 0) {
      colors.r[p] = colors.g[p] = colors.b[p] = colors.a[p] = 0.0f;
      continue;
    }
    const Vec4 c = pixels[column];
    colors.r[p] = c.x;
    colors.g[p] = c.y;
    colors.b[p] = c.z;
    colors.a[p] = c.w;
    mask |= uint64_t{1} << i;
  }
  if (mask != 0) complete_span(triangle, state, framebuffer, y, x0, count, mask, colors);
}

void complete_span(const SetupTriangle& triangle, const FragmentState& state,
                   Framebuffer& framebuffer, int y, int x0, int count, uint64_t mask,
                   SpanColors& colors, const SmoothShape* smooth) {
  if (state.fog.enabled) fog_span(triangle, state.fog, y, x0, mask, colors);
  if (smooth && state.multisample)
    mask =
        region_sample_mask(*smooth, sample_positions(state.samples)[triangle.sample], y, x0, mask);
  else if (smooth)
    mask = apply_smooth_coverage(*smooth, y, x0, mask, colors);
  if (state.alpha_to_coverage || state.alpha_to_one)
    mask = multisample_alpha_span(state, triangle.sample, mask, colors);
  if (mask == 0) return;
  if (state.alpha_test.enabled)
    mask =
        alpha_test_span(state.alpha_test, is_unorm8_format(framebuffer.color.format), colors, mask);
  if (mask == 0) return;
  mask = stencil_and_depth_span(triangle, state, framebuffer, y, x0, count, mask);
  if (mask == 0) return;
  if (state.logic_op.enabled)
    logic_op_span(state.logic_op.op, framebuffer.color, y, x0, mask, colors);
  else if (state.blend.enabled)
    blend_span(state.blend, framebuffer.color, y, x0, mask, colors, state.srgb);
  if (state.srgb) encode_srgb_span(mask, colors);
  if (state.dither) dither_span(state.channel_bits, y, x0, mask, colors);
  state.write_color(framebuffer.color, y, x0, count, mask, colors, state.color_mask);
}

}  // namespace candela::pipeline
