#include "pipeline/texture_env.hpp"

#include <algorithm>
#include <bit>

namespace candela::pipeline {
namespace {

bool has_color(TextureBaseFormat f) {
  return f != TextureBaseFormat::kAlpha;
}
bool has_alpha(TextureBaseFormat f) {
  return f == TextureBaseFormat::kAlpha || f == TextureBaseFormat::kLuminanceAlpha ||
         f == TextureBaseFormat::kIntensity || f == TextureBaseFormat::kRgba;
}

Vec3 rgb(Vec4 c) {
  return {c.x, c.y, c.z};
}
Vec4 with_alpha(Vec3 c, float a) {
  return {c.x, c.y, c.z, a};
}

Vec4 clamp01(Vec4 c) {
  auto clamp = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };
  return {clamp(c.x), clamp(c.y), clamp(c.z), clamp(c.w)};
}

// Tables 3.22 and 3.23. `f` incoming, `s` texel, `c` the environment colour.
[[gnu::always_inline]] inline Vec4 classic_env(TextureEnvMode mode, TextureBaseFormat format,
                                               Vec4 f, Vec4 s, Vec4 c) {
  const bool color = has_color(format), alpha = has_alpha(format);
  const bool intensity = format == TextureBaseFormat::kIntensity;
  const Vec3 cf = rgb(f), cs = rgb(s), cc = rgb(c);
  switch (mode) {
    case TextureEnvMode::kReplace:
      return with_alpha(color ? cs : cf, alpha ? s.w : f.w);
    case TextureEnvMode::kModulate:
      return with_alpha(color ? cf * cs : cf, alpha ? f.w * s.w : f.w);
    case TextureEnvMode::kDecal:
      if (format == TextureBaseFormat::kRgb) return with_alpha(cs, f.w);
      if (format == TextureBaseFormat::kRgba) return with_alpha(cf * (1.0f - s.w) + cs * s.w, f.w);
      return f;
    case TextureEnvMode::kBlend: {
      const Vec3 blended = cf * (Vec3{1, 1, 1} - cs) + cc * cs;
      const float a = intensity ? f.w * (1.0f - s.w) + c.w * s.w : alpha ? f.w * s.w : f.w;
      return with_alpha(color ? blended : cf, a);
    }
    case TextureEnvMode::kAdd: {
      const float a = intensity ? f.w + s.w : alpha ? f.w * s.w : f.w;
      return clamp01(with_alpha(color ? cf + cs : cf, a));
    }
    case TextureEnvMode::kCombine:
      break;
  }
  return f;
}

Vec4 combine_source(const CombineArgument& argument, const TextureUnit& unit,
                    const TextureEnvInputs& in) {
  switch (argument.source) {
    case CombineSource::kTexture:
      return in.texels[static_cast<size_t>(in.unit)];
    case CombineSource::kTextureUnit:
      return argument.unit < in.texels.size() ? in.texels[argument.unit] : Vec4{0, 0, 0, 1};
    case CombineSource::kConstant:
      return unit.env_color;
    case CombineSource::kPrimaryColor:
      return in.primary;
    case CombineSource::kPrevious:
      break;
  }
  return in.previous;
}

// Table 3.25: the operand of an RGB argument (all three channels) and of
// an alpha argument (the fourth).
Vec3 rgb_operand(CombineOperand operand, Vec4 v) {
  switch (operand) {
    case CombineOperand::kSrcColor:
      return rgb(v);
    case CombineOperand::kOneMinusSrcColor:
      return Vec3{1, 1, 1} - rgb(v);
    case CombineOperand::kSrcAlpha:
      return {v.w, v.w, v.w};
    case CombineOperand::kOneMinusSrcAlpha:
      break;
  }
  return {1.0f - v.w, 1.0f - v.w, 1.0f - v.w};
}
float alpha_operand(CombineOperand operand, Vec4 v) {
  return operand == CombineOperand::kOneMinusSrcAlpha ||
                 operand == CombineOperand::kOneMinusSrcColor
             ? 1.0f - v.w
             : v.w;
}

// Table 3.24 on three arguments of any channel count.
template <class T>
T combine(CombineFunction function, T a0, T a1, T a2) {
  switch (function) {
    case CombineFunction::kReplace:
      return a0;
    case CombineFunction::kModulate:
      return a0 * a1;
    case CombineFunction::kAdd:
      return a0 + a1;
    case CombineFunction::kAddSigned:
      return a0 + a1 - T(0.5f);
    case CombineFunction::kInterpolate:
      return a0 * a2 + a1 * (T(1.0f) - a2);
    case CombineFunction::kSubtract:
      return a0 - a1;
    case CombineFunction::kDot3Rgb:
    case CombineFunction::kDot3Rgba:
      break;  // handled by the caller (needs all three channels)
  }
  return a0;
}

Vec4 combine_env(const TextureUnit& unit, const TextureEnvInputs& in) {
  const TextureCombine& c = unit.combine;
  std::array<Vec3, 3> rgb_args;
  std::array<float, 3> alpha_args;
  for (size_t k = 0; k < 3; ++k) {
    rgb_args[k] =
        rgb_operand(c.rgb_arguments[k].operand, combine_source(c.rgb_arguments[k], unit, in));
    alpha_args[k] =
        alpha_operand(c.alpha_arguments[k].operand, combine_source(c.alpha_arguments[k], unit, in));
  }
  Vec3 color;
  const bool dot3 = c.rgb == CombineFunction::kDot3Rgb || c.rgb == CombineFunction::kDot3Rgba;
  if (dot3) {
    const Vec3 a = rgb_args[0] - Vec3{0.5f, 0.5f, 0.5f}, b = rgb_args[1] - Vec3{0.5f, 0.5f, 0.5f};
    const float d = 4.0f * (a.x * b.x + a.y * b.y + a.z * b.z);
    color = {d, d, d};
  } else {
    auto channel = [&](int i) {
      return combine(c.rgb, rgb_args[0][i], rgb_args[1][i], rgb_args[2][i]);
    };
    color = {channel(0), channel(1), channel(2)};
  }
  color = color * c.rgb_scale;
  // DOT3_RGBA writes the dot product into alpha too, ignoring the alpha
  // function (GL 1.3 §3.8.13).
  const float alpha =
      c.rgb == CombineFunction::kDot3Rgba
          ? color.x
          : combine(c.alpha, alpha_args[0], alpha_args[1], alpha_args[2]) * c.alpha_scale;
  return clamp01(with_alpha(color, alpha));
}

// classic_env over a span, with the mode and format fixed so the compiler
// folds the table lookups out of the loop.
template <TextureEnvMode kMode, TextureBaseFormat kFormat>
void classic_env_span(Vec4 env_color, const float* texels, uint64_t mask, SpanColors& colors) {
  for (; mask != 0; mask &= mask - 1) {
    const auto i = static_cast<size_t>(std::countr_zero(mask));
    const float* t = texels + 4 * i;
    const Vec4 out =
        classic_env(kMode, kFormat, {colors.r[i], colors.g[i], colors.b[i], colors.a[i]},
                    {t[0], t[1], t[2], t[3]}, env_color);
    colors.r[i] = out.x;
    colors.g[i] = out.y;
    colors.b[i] = out.z;
    colors.a[i] = out.w;
  }
}

template <TextureEnvMode kMode>
ClassicEnvSpan classic_env_span_for(TextureBaseFormat format) {
  switch (format) {
    case TextureBaseFormat::kAlpha:
      return classic_env_span<kMode, TextureBaseFormat::kAlpha>;
    case TextureBaseFormat::kLuminance:
      return classic_env_span<kMode, TextureBaseFormat::kLuminance>;
    case TextureBaseFormat::kLuminanceAlpha:
      return classic_env_span<kMode, TextureBaseFormat::kLuminanceAlpha>;
    case TextureBaseFormat::kIntensity:
      return classic_env_span<kMode, TextureBaseFormat::kIntensity>;
    case TextureBaseFormat::kRgb:
      return classic_env_span<kMode, TextureBaseFormat::kRgb>;
    case TextureBaseFormat::kRgba:
      break;
  }
  return classic_env_span<kMode, TextureBaseFormat::kRgba>;
}

}  // namespace

ClassicEnvSpan choose_classic_env_span(TextureEnvMode mode, TextureBaseFormat format) {
  switch (mode) {
    case TextureEnvMode::kModulate:
      return classic_env_span_for<TextureEnvMode::kModulate>(format);
    case TextureEnvMode::kDecal:
      return classic_env_span_for<TextureEnvMode::kDecal>(format);
    case TextureEnvMode::kReplace:
      return classic_env_span_for<TextureEnvMode::kReplace>(format);
    case TextureEnvMode::kBlend:
      return classic_env_span_for<TextureEnvMode::kBlend>(format);
    case TextureEnvMode::kAdd:
      return classic_env_span_for<TextureEnvMode::kAdd>(format);
    case TextureEnvMode::kCombine:
      break;
  }
  return nullptr;
}

Vec4 apply_texture_env(const TextureUnit& unit, TextureBaseFormat format,
                       const TextureEnvInputs& in) {
  if (unit.env_mode == TextureEnvMode::kCombine) return combine_env(unit, in);
  return classic_env(unit.env_mode, format, in.previous, in.texels[static_cast<size_t>(in.unit)],
                     unit.env_color);
}

}  // namespace candela::pipeline
