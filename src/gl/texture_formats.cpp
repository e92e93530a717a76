#include "gl/texture_formats.hpp"

#include <array>

namespace candela::gl {
namespace {

using Base = pipeline::TextureBaseFormat;

struct FormatRow {
  GLint internal_format;
  Base base;
};

// Table 3.16 (sized formats) with the unsized ones of table 3.15, the
// GL 1.0 component counts and the GL 1.3 generic compressed formats.
constexpr std::array kFormats{
    FormatRow{1, Base::kLuminance},
    FormatRow{2, Base::kLuminanceAlpha},
    FormatRow{3, Base::kRgb},
    FormatRow{4, Base::kRgba},
    FormatRow{GL_ALPHA, Base::kAlpha},
    FormatRow{GL_ALPHA4, Base::kAlpha},
    FormatRow{GL_ALPHA8, Base::kAlpha},
    FormatRow{GL_ALPHA12, Base::kAlpha},
    FormatRow{GL_ALPHA16, Base::kAlpha},
    FormatRow{GL_COMPRESSED_ALPHA, Base::kAlpha},
    FormatRow{GL_LUMINANCE, Base::kLuminance},
    FormatRow{GL_LUMINANCE4, Base::kLuminance},
    FormatRow{GL_LUMINANCE8, Base::kLuminance},
    FormatRow{GL_LUMINANCE12, Base::kLuminance},
    FormatRow{GL_LUMINANCE16, Base::kLuminance},
    FormatRow{GL_COMPRESSED_LUMINANCE, Base::kLuminance},
    FormatRow{GL_LUMINANCE_ALPHA, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE4_ALPHA4, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE6_ALPHA2, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE8_ALPHA8, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE12_ALPHA4, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE12_ALPHA12, Base::kLuminanceAlpha},
    FormatRow{GL_LUMINANCE16_ALPHA16, Base::kLuminanceAlpha},
    FormatRow{GL_COMPRESSED_LUMINANCE_ALPHA, Base::kLuminanceAlpha},
    FormatRow{GL_INTENSITY, Base::kIntensity},
    FormatRow{GL_INTENSITY4, Base::kIntensity},
    FormatRow{GL_INTENSITY8, Base::kIntensity},
    FormatRow{GL_INTENSITY12, Base::kIntensity},
    FormatRow{GL_INTENSITY16, Base::kIntensity},
    FormatRow{GL_COMPRESSED_INTENSITY, Base::kIntensity},
    FormatRow{GL_RGB, Base::kRgb},
    FormatRow{GL_R3_G3_B2, Base::kRgb},
    FormatRow{GL_RGB4, Base::kRgb},
    FormatRow{GL_RGB5, Base::kRgb},
    FormatRow{GL_RGB8, Base::kRgb},
    FormatRow{GL_RGB10, Base::kRgb},
    FormatRow{GL_RGB12, Base::kRgb},
    FormatRow{GL_RGB16, Base::kRgb},
    FormatRow{GL_COMPRESSED_RGB, Base::kRgb},
    FormatRow{GL_RGBA, Base::kRgba},
    FormatRow{GL_RGBA2, Base::kRgba},
    FormatRow{GL_RGBA4, Base::kRgba},
    FormatRow{GL_RGB5_A1, Base::kRgba},
    FormatRow{GL_RGBA8, Base::kRgba},
    FormatRow{GL_RGB10_A2, Base::kRgba},
    FormatRow{GL_RGBA12, Base::kRgba},
    FormatRow{GL_RGBA16, Base::kRgba},
    FormatRow{GL_COMPRESSED_RGBA, Base::kRgba},
};

}  // namespace

std::optional<pipeline::TextureBaseFormat> base_format_of(GLint internal_format) {
  for (const FormatRow& row : kFormats)
    if (row.internal_format == internal_format) return row.base;
  return std::nullopt;
}

uint32_t texel_of_base_format(pipeline::TextureBaseFormat base, uint32_t rgba) {
  const uint32_t r = rgba & 0xFFu, g = (rgba >> 8) & 0xFFu, b = (rgba >> 16) & 0xFFu;
  const uint32_t a = rgba >> 24;
  switch (base) {
    case Base::kAlpha:
      return pack_rgba8(0, 0, 0, a);
    case Base::kLuminance:
      return pack_rgba8(r, r, r, 255);
    case Base::kLuminanceAlpha:
      return pack_rgba8(r, r, r, a);
    case Base::kIntensity:
      return pack_rgba8(r, r, r, r);
    case Base::kRgb:
      return pack_rgba8(r, g, b, 255);
    case Base::kRgba:
      break;
  }
  return rgba;
}

void texels_of_base_format(pipeline::TextureBaseFormat base, uint32_t* texels, size_t count) {
  auto convert = [&](auto texel_of) {
    for (size_t i = 0; i < count; ++i) texels[i] = texel_of(texels[i]);
  };
  switch (base) {
    case Base::kAlpha:
      return convert([](uint32_t t) { return t & 0xFF000000u; });
    case Base::kLuminance:
      return convert([](uint32_t t) { return (t & 0xFFu) * 0x010101u | 0xFF000000u; });
    case Base::kLuminanceAlpha:
      return convert([](uint32_t t) { return (t & 0xFFu) * 0x010101u | (t & 0xFF000000u); });
    case Base::kIntensity:
      return convert([](uint32_t t) { return (t & 0xFFu) * 0x01010101u; });
    case Base::kRgb:
      return convert([](uint32_t t) { return t | 0xFF000000u; });
    case Base::kRgba:
      return;
  }
}

uint32_t texel_for_readback(pipeline::TextureBaseFormat base, uint32_t texel) {
  const uint32_t r = texel & 0xFFu, a = texel >> 24;
  switch (base) {
    case Base::kLuminance:
      return pack_rgba8(r, 0, 0, 255);
    case Base::kLuminanceAlpha:
      return pack_rgba8(r, 0, 0, a);
    case Base::kIntensity:
      return pack_rgba8(r, 0, 0, 255);
    default:
      return texel;  // alpha and RGB(A) texels already hold 0 and 1 where absent
  }
}

std::optional<int> texture_component_size(pipeline::TextureBaseFormat base, GLenum pname) {
  const bool rgb = base == Base::kRgb || base == Base::kRgba;
  const bool alpha = base == Base::kAlpha || base == Base::kLuminanceAlpha || base == Base::kRgba;
  const bool luminance = base == Base::kLuminance || base == Base::kLuminanceAlpha;
  switch (pname) {
    case GL_TEXTURE_RED_SIZE:
    case GL_TEXTURE_GREEN_SIZE:
    case GL_TEXTURE_BLUE_SIZE:
      return rgb ? 8 : 0;
    case GL_TEXTURE_ALPHA_SIZE:
      return alpha ? 8 : 0;
    case GL_TEXTURE_LUMINANCE_SIZE:
      return luminance ? 8 : 0;
    case GL_TEXTURE_INTENSITY_SIZE:
      return base == Base::kIntensity ? 8 : 0;
    case GL_TEXTURE_DEPTH_SIZE:
      return 0;
    default:
      return std::nullopt;
  }
}

}  // namespace candela::gl
