#include "raster/display.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace candela::raster {

float clamp_unit(float value) {
  if (!(value > 0.0f)) return 0.0f;  // also NaN
  return value < 1.0f ? value : 1.0f;
}

namespace {

bool valid_gamma(float gamma) {
  return std::isfinite(gamma) && gamma > 0.0f;
}

}  // namespace

float gamma_encode(float linear, float gamma) {
  const float v = clamp_unit(linear);
  return valid_gamma(gamma) ? clamp_unit(std::pow(v, 1.0f / gamma)) : v;
}

float gamma_decode(float encoded, float gamma) {
  const float v = clamp_unit(encoded);
  return valid_gamma(gamma) ? clamp_unit(std::pow(v, gamma)) : v;
}

float srgb_encode(float linear) {
  const double v = clamp_unit(linear);
  // The knee constants of IEC 61966-2-1; both pieces meet there to 1e-7.
  const double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return clamp_unit(static_cast<float>(encoded));
}

float srgb_decode(float encoded) {
  const double v = clamp_unit(encoded);
  const double linear = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  return clamp_unit(static_cast<float>(linear));
}

float transfer_encode(TransferFunction transfer, float linear) {
  switch (transfer.curve) {
    case TransferCurve::kSrgb:
      return srgb_encode(linear);
    case TransferCurve::kGamma:
      return gamma_encode(linear, transfer.gamma);
    case TransferCurve::kLinear:
      break;
  }
  return clamp_unit(linear);
}

float transfer_decode(TransferFunction transfer, float encoded) {
  switch (transfer.curve) {
    case TransferCurve::kSrgb:
      return srgb_decode(encoded);
    case TransferCurve::kGamma:
      return gamma_decode(encoded, transfer.gamma);
    case TransferCurve::kLinear:
      break;
  }
  return clamp_unit(encoded);
}

BayerMatrix make_bayer_matrix(int size) {
  int target = 1;
  while (target * 2 <= std::min(size, kBayerMaxSize)) target *= 2;
  BayerMatrix matrix{1, {0}};
  // Each doubling puts 4·M + {0, 2, 3, 1} in the four quadrants, so the
  // smallest new indices land as far apart as possible.
  constexpr std::array<int, 4> kQuadrantOffset{0, 2, 3, 1};  // TL, TR, BL, BR
  while (matrix.size < target) {
    const int n = matrix.size;
    BayerMatrix next{2 * n, std::vector<int>(size_t(4 * n * n))};
    for (int y = 0; y < 2 * n; ++y) {
      for (int x = 0; x < 2 * n; ++x) {
        const int quadrant = (y >= n ? 2 : 0) + (x >= n ? 1 : 0);
        next.values[size_t(y) * size_t(2 * n) + size_t(x)] =
            4 * matrix.at(x, y) + kQuadrantOffset[size_t(quadrant)];
      }
    }
    matrix = std::move(next);
  }
  return matrix;
}

uint32_t unorm_max_level(int bits) {
  return (uint32_t{1} << std::clamp(bits, 1, 16)) - 1;
}

uint32_t quantize_unorm(float encoded, int bits, float threshold) {
  const uint32_t max_level = unorm_max_level(bits);
  const double t = threshold >= 0.0f && threshold < 1.0f ? threshold : 0.5;
  const double level = std::floor(double(clamp_unit(encoded)) * max_level + t);
  return std::min(static_cast<uint32_t>(level), max_level);
}

float dequantize_unorm(uint32_t level, int bits) {
  const uint32_t max_level = unorm_max_level(bits);
  return float(std::min(level, max_level)) / float(max_level);
}

uint16_t pack_rgb565(Vec3 encoded, float threshold) {
  return static_cast<uint16_t>(quantize_unorm(encoded.x, 5, threshold) << 11 |
                               quantize_unorm(encoded.y, 6, threshold) << 5 |
                               quantize_unorm(encoded.z, 5, threshold));
}

Vec3 unpack_rgb565(uint16_t pixel) {
  return {dequantize_unorm(pixel >> 11, 5), dequantize_unorm((pixel >> 5) & 0x3f, 6),
          dequantize_unorm(pixel & 0x1f, 5)};
}

uint8_t pack_rgb332(Vec3 encoded, float threshold) {
  return static_cast<uint8_t>(quantize_unorm(encoded.x, 3, threshold) << 5 |
                              quantize_unorm(encoded.y, 3, threshold) << 2 |
                              quantize_unorm(encoded.z, 2, threshold));
}

Vec3 unpack_rgb332(uint8_t pixel) {
  return {dequantize_unorm(pixel >> 5, 3), dequantize_unorm((pixel >> 2) & 0x7, 3),
          dequantize_unorm(pixel & 0x3, 2)};
}

ChannelBits channel_bits(PixelFormat format) {
  switch (format) {
    case PixelFormat::kRgb565:
      return {5, 6, 5, 0};
    case PixelFormat::kRgb332:
      return {3, 3, 2, 0};
    case PixelFormat::kRgba8888:
      break;
  }
  return {8, 8, 8, 8};
}

ImageRgbaF encode_image(const ImageRgbaF& linear, TransferFunction transfer) {
  ImageRgbaF out(linear.width(), linear.height());
  for (size_t i = 0; i < linear.size(); ++i) {
    const Vec4 c = linear.data()[i];
    out.data()[i] = {transfer_encode(transfer, c.x), transfer_encode(transfer, c.y),
                     transfer_encode(transfer, c.z), clamp_unit(c.w)};
  }
  return out;
}

namespace {

using Levels = std::array<uint32_t, 4>;

std::array<int, 4> bits_array(ChannelBits bits) {
  return {bits.r, bits.g, bits.b, bits.a};
}

// Error diffusion, one row of carried error per channel for this row and the
// next (with a guard cell at each end so the weights need no edge tests).
template <class Sink>
void quantize_floyd_steinberg(const ImageRgbaF& encoded, ChannelBits channel, Sink&& sink) {
  const std::array<int, 4> bits = bits_array(channel);
  const size_t width = size_t(encoded.width());
  std::vector<Vec4> current(width + 2), next(width + 2);
  for (int y = 0; y < encoded.height(); ++y) {
    std::fill(next.begin(), next.end(), Vec4{});
    for (int x = 0; x < encoded.width(); ++x) {
      const Vec4 pixel = encoded.at(x, y);
      const size_t i = size_t(x) + 1;
      Levels levels{};
      Vec4 error{};
      for (int c = 0; c < 4; ++c) {
        if (bits[size_t(c)] <= 0) continue;
        if (c == 3) {  // alpha is rounded, not dithered
          levels[3] = quantize_unorm(pixel.w, bits[3]);
          continue;
        }
        // Clamping before adding the carried error keeps NaN from spreading.
        const float value = clamp_unit(pixel[c]) + current[i][c];
        levels[size_t(c)] = quantize_unorm(value, bits[size_t(c)]);
        error[c] = value - dequantize_unorm(levels[size_t(c)], bits[size_t(c)]);
      }
      current[i + 1] += error * (7.0f / 16.0f);
      next[i - 1] += error * (3.0f / 16.0f);
      next[i] += error * (5.0f / 16.0f);
      next[i + 1] += error * (1.0f / 16.0f);
      sink(x, y, levels);
    }
    std::swap(current, next);
  }
}

// sink(x, y, levels) per pixel, in row order; channels with 0 bits get level 0.
template <class Sink>
void quantize_levels(const ImageRgbaF& encoded, ChannelBits channel, DitherOptions dither,
                     Sink&& sink) {
  if (dither.method == Dither::kFloydSteinberg) {
    quantize_floyd_steinberg(encoded, channel, sink);
    return;
  }
  const std::array<int, 4> bits = bits_array(channel);
  const BayerMatrix bayer =
      make_bayer_matrix(dither.method == Dither::kOrdered ? dither.bayer_size : 1);
  for (int y = 0; y < encoded.height(); ++y) {
    for (int x = 0; x < encoded.width(); ++x) {
      const Vec4 pixel = encoded.at(x, y);
      const float threshold = dither.method == Dither::kOrdered ? bayer.threshold(x, y) : 0.5f;
      Levels levels{};
      for (int c = 0; c < 4; ++c) {
        if (bits[size_t(c)] <= 0) continue;
        levels[size_t(c)] = quantize_unorm(pixel[c], bits[size_t(c)], c == 3 ? 0.5f : threshold);
      }
      sink(x, y, levels);
    }
  }
}

uint8_t level_to_8bit(uint32_t level, int bits) {
  return to_unorm8(dequantize_unorm(level, bits));
}

}  // namespace

ImageRgba8 quantize_image_rgba8(const ImageRgbaF& encoded, DitherOptions dither) {
  ImageRgba8 out(encoded.width(), encoded.height());
  quantize_levels(encoded, channel_bits(PixelFormat::kRgba8888), dither,
                  [&](int x, int y, const Levels& l) {
                    out.at(x, y) = {uint8_t(l[0]), uint8_t(l[1]), uint8_t(l[2]), uint8_t(l[3])};
                  });
  return out;
}

std::vector<uint16_t> quantize_image_rgb565(const ImageRgbaF& encoded, DitherOptions dither) {
  std::vector<uint16_t> out(encoded.size());
  const size_t width = size_t(encoded.width());
  quantize_levels(
      encoded, channel_bits(PixelFormat::kRgb565), dither, [&](int x, int y, const Levels& l) {
        out[size_t(y) * width + size_t(x)] = static_cast<uint16_t>(l[0] << 11 | l[1] << 5 | l[2]);
      });
  return out;
}

std::vector<uint8_t> quantize_image_rgb332(const ImageRgbaF& encoded, DitherOptions dither) {
  std::vector<uint8_t> out(encoded.size());
  const size_t width = size_t(encoded.width());
  quantize_levels(
      encoded, channel_bits(PixelFormat::kRgb332), dither, [&](int x, int y, const Levels& l) {
        out[size_t(y) * width + size_t(x)] = static_cast<uint8_t>(l[0] << 5 | l[1] << 2 | l[2]);
      });
  return out;
}

ImageRgba8 expand_rgb565(std::span<const uint16_t> pixels, int width, int height) {
  if (width <= 0 || height <= 0 || pixels.size() != size_t(width) * size_t(height)) return {};
  ImageRgba8 out(width, height);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const uint16_t p = pixels[i];
    out.data()[i] = {level_to_8bit(p >> 11, 5), level_to_8bit((p >> 5) & 0x3f, 6),
                     level_to_8bit(p & 0x1f, 5), 255};
  }
  return out;
}

ImageRgba8 expand_rgb332(std::span<const uint8_t> pixels, int width, int height) {
  if (width <= 0 || height <= 0 || pixels.size() != size_t(width) * size_t(height)) return {};
  ImageRgba8 out(width, height);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const uint8_t p = pixels[i];
    out.data()[i] = {level_to_8bit(p >> 5, 3), level_to_8bit((p >> 2) & 0x7, 3),
                     level_to_8bit(p & 0x3, 2), 255};
  }
  return out;
}

Vec3 tone_map(Vec3 linear, ToneMapping tone) {
  const float scale = std::exp2(std::isfinite(tone.exposure) ? tone.exposure : 0.0f);
  auto finite = [](float v) { return v == v ? (v > 3.0e38f ? 3.0e38f : v) : 0.0f; };
  const Vec3 c{finite(linear.x) * scale, finite(linear.y) * scale, finite(linear.z) * scale};
  switch (tone.curve) {
    case ToneCurve::kReinhard: {
      const float luminance = 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
      if (!(luminance > 0.0f)) return {0, 0, 0};
      const float ratio = 1.0f / (1.0f + luminance);  // L_d / L
      return {clamp_unit(c.x * ratio), clamp_unit(c.y * ratio), clamp_unit(c.z * ratio)};
    }
    case ToneCurve::kAces: {
      auto aces = [](float x) {
        x = x > 0.0f ? (x < 1.0e18f ? x : 1.0e18f) : 0.0f;
        return clamp_unit(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f));
      };
      return {aces(c.x), aces(c.y), aces(c.z)};
    }
    case ToneCurve::kClip:
      break;
  }
  return {clamp_unit(c.x), clamp_unit(c.y), clamp_unit(c.z)};
}

ImageRgbaF tone_map_image(const ImageRgbaF& linear, ToneMapping tone) {
  ImageRgbaF out(linear.width(), linear.height());
  for (int y = 0; y < linear.height(); ++y)
    for (int x = 0; x < linear.width(); ++x) {
      const Vec4 p = linear.at(x, y);
      const Vec3 c = tone_map({p.x, p.y, p.z}, tone);
      out.at(x, y) = {c.x, c.y, c.z, p.w};
    }
  return out;
}

ImageRgba8 display_image(const ImageRgbaF& linear, const DisplayOptions& options) {
  const bool identity = options.tone.curve == ToneCurve::kClip && options.tone.exposure == 0.0f;
  const ImageRgbaF encoded =
      encode_image(identity ? linear : tone_map_image(linear, options.tone), options.transfer);
  switch (options.format) {
    case PixelFormat::kRgb565:
      return expand_rgb565(quantize_image_rgb565(encoded, options.dither), encoded.width(),
                           encoded.height());
    case PixelFormat::kRgb332:
      return expand_rgb332(quantize_image_rgb332(encoded, options.dither), encoded.width(),
                           encoded.height());
    case PixelFormat::kRgba8888:
      break;
  }
  return quantize_image_rgba8(encoded, options.dither);
}

}  // namespace candela::raster
