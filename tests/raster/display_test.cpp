#include "raster/display.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(Srgb, KnownValues) {
  EXPECT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_encode(1.0f), 1.0f);
  EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-5);
  EXPECT_NEAR(srgb_encode(0.18f), 0.461356f, 1e-5);
  EXPECT_NEAR(srgb_encode(0.001f), 0.01292f, 1e-7);  // linear segment
  EXPECT_NEAR(srgb_decode(0.5f), 0.214041f, 1e-5);
  EXPECT_NEAR(srgb_decode(0.02f), 0.02f / 12.92f, 1e-8);
  // The two pieces meet at the knee.
  EXPECT_NEAR(srgb_encode(0.0031308f), 0.04045f, 1e-5);
  EXPECT_NEAR(srgb_encode(0.0031307f), srgb_encode(0.0031309f), 1e-5);
  EXPECT_NEAR(srgb_decode(0.04044f), srgb_decode(0.04046f), 1e-5);
  // 8-bit sRGB 188 is the usual encoding of linear 0.5.
  EXPECT_EQ(to_unorm8(srgb_encode(0.5f)), 188);
}

TEST(Srgb, RoundTripAndMonotone) {
  float previous = -1.0f;
  for (int i = 0; i <= 10000; ++i) {
    const float v = float(i) / 10000.0f;
    ASSERT_NEAR(srgb_decode(srgb_encode(v)), v, 2e-6f * std::max(1.0f, v * 10));
    ASSERT_NEAR(srgb_encode(srgb_decode(v)), v, 2e-6f);
    const float e = srgb_encode(v);
    ASSERT_GE(e, previous);
    previous = e;
  }
  // All 256 8-bit codes survive decode → encode → 8 bits.
  for (int code = 0; code < 256; ++code) {
    ASSERT_EQ(to_unorm8(srgb_encode(srgb_decode(float(code) / 255.0f))), code);
  }
}

TEST(Gamma, RoundTripAndKnownValues) {
  EXPECT_NEAR(gamma_encode(0.25f, 2.0f), 0.5f, 1e-6);
  EXPECT_NEAR(gamma_decode(0.5f, 2.0f), 0.25f, 1e-6);
  EXPECT_NEAR(gamma_encode(0.5f, 2.2f), std::pow(0.5f, 1.0f / 2.2f), 1e-6);
  for (float gamma : {1.0f, 1.8f, 2.2f, 2.4f}) {
    for (int i = 0; i <= 1000; ++i) {
      const float v = float(i) / 1000.0f;
      ASSERT_NEAR(gamma_decode(gamma_encode(v, gamma), gamma), v, 1e-5f);
    }
  }
  // A nonsensical gamma leaves values unchanged rather than making NaN.
  for (float gamma : {0.0f, -2.0f, kNan, kInf}) {
    EXPECT_EQ(gamma_encode(0.3f, gamma), 0.3f);
    EXPECT_EQ(gamma_decode(0.3f, gamma), 0.3f);
  }
}

TEST(Transfer, NonFiniteAndOutOfRangeInputClamps) {
  for (TransferFunction t :
       {TransferFunction{TransferCurve::kSrgb, 2.2f}, TransferFunction{TransferCurve::kGamma, 2.2f},
        TransferFunction{TransferCurve::kLinear, 2.2f}}) {
    EXPECT_EQ(transfer_encode(t, kNan), 0.0f);
    EXPECT_EQ(transfer_encode(t, -kInf), 0.0f);
    EXPECT_EQ(transfer_encode(t, kInf), 1.0f);
    EXPECT_EQ(transfer_encode(t, -3.0f), 0.0f);
    EXPECT_EQ(transfer_encode(t, 7.0f), 1.0f);
    EXPECT_EQ(transfer_decode(t, kNan), 0.0f);
    EXPECT_EQ(transfer_decode(t, kInf), 1.0f);
  }
  EXPECT_EQ(quantize_unorm(kNan, 8), 0u);
  EXPECT_EQ(quantize_unorm(kInf, 8), 255u);
  EXPECT_EQ(quantize_unorm(-kInf, 5), 0u);
  EXPECT_EQ(quantize_unorm(0.5f, 8, kNan), 128u);  // a bad threshold rounds
  EXPECT_EQ(pack_rgb565({kNan, kInf, -1.0f}), 0x07e0);
  EXPECT_EQ(pack_rgb332({kInf, kNan, kInf}), 0xe3);
}

TEST(Bayer, KnownSmallMatrices) {
  EXPECT_EQ(make_bayer_matrix(1).values, std::vector<int>{0});
  EXPECT_EQ(make_bayer_matrix(2).values, (std::vector<int>{0, 2, 3, 1}));
  EXPECT_EQ(make_bayer_matrix(4).values,
            (std::vector<int>{0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5}));
  // Sizes round down to a power of two and are clamped.
  EXPECT_EQ(make_bayer_matrix(6).size, 4);
  EXPECT_EQ(make_bayer_matrix(0).size, 1);
  EXPECT_EQ(make_bayer_matrix(-5).size, 1);
  EXPECT_EQ(make_bayer_matrix(100000).size, kBayerMaxSize);
}

TEST(Bayer, PermutationWithDispersedPrefixes) {
  for (int n : {2, 4, 8, 16}) {
    const BayerMatrix m = make_bayer_matrix(n);
    ASSERT_EQ(m.size, n);
    std::vector<int> sorted = m.values;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected(size_t(n * n));
    std::iota(expected.begin(), expected.end(), 0);
    ASSERT_EQ(sorted, expected);
    // Indices 0..4^k−1 fall one in each (n/2^k)-sized aligned block.
    for (int k = 1; (1 << k) <= n; ++k) {
      const int block = n >> k;
      std::vector<int> count(size_t(1 << (2 * k)), 0);
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          if (m.at(x, y) < (1 << (2 * k))) ++count[size_t((y / block) * (1 << k) + x / block)];
        }
      }
      ASSERT_EQ(count, std::vector<int>(count.size(), 1)) << "n=" << n << " k=" << k;
    }
    // The recursion: quadrant offset in the low two bits, the half-size
    // matrix (tiled) in the rest.
    const BayerMatrix half = make_bayer_matrix(n / 2);
    const BayerMatrix two = make_bayer_matrix(2);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        ASSERT_EQ(m.at(x, y), 4 * half.at(x, y) + two.at(x / (n / 2), y / (n / 2)));
      }
    }
    // Tiling: any coordinate, negative included, reads the matrix.
    EXPECT_EQ(m.at(-1, -1), m.at(n - 1, n - 1));
    EXPECT_EQ(m.at(n + 1, 2 * n), m.at(1, 0));
  }
}

ImageRgbaF flat_image(int width, int height, Vec4 colour) {
  return ImageRgbaF(width, height, colour);
}

double mean_channel(const ImageRgba8& image, int channel) {
  double sum = 0;
  for (size_t i = 0; i < image.size(); ++i) {
    const Rgba8 p = image.data()[i];
    sum += (channel == 0 ? p.r : channel == 1 ? p.g : p.b) / 255.0;
  }
  return sum / double(image.size());
}

// Mean of one channel of packed RGB332 pixels, from the exact levels.
double mean_rgb332(const std::vector<uint8_t>& pixels, int channel) {
  double sum = 0;
  for (uint8_t p : pixels) sum += unpack_rgb332(p)[channel];
  return sum / double(pixels.size());
}

TEST(OrderedDither, FlatGreyKeepsItsMeanWithinAFractionOfAStep) {
  // RGB332 has steps of 1/3 in blue and 1/7 in red: the harshest test of the
  // mean. An n×n matrix has n² thresholds, so the mean of a flat region is
  // right to half a threshold spacing: 0.5 / n² of a step.
  for (int bayer : {2, 4, 8}) {
    const double spacing = 1.0 / (bayer * bayer);
    double worst_undithered = 0;
    for (int i = 0; i <= 40; ++i) {
      const float grey = float(i) / 40.0f;
      const ImageRgbaF image = flat_image(32, 32, {grey, grey, grey, 1.0f});
      const std::vector<uint8_t> dithered = quantize_image_rgb332(image, {Dither::kOrdered, bayer});
      ASSERT_NEAR(mean_rgb332(dithered, 2), grey, 0.5 * spacing / 3.0 + 1e-6) << "bayer " << bayer;
      ASSERT_NEAR(mean_rgb332(dithered, 0), grey, 0.5 * spacing / 7.0 + 1e-6) << "bayer " << bayer;
      const std::vector<uint8_t> plain = quantize_image_rgb332(image);
      worst_undithered = std::max(worst_undithered, std::fabs(mean_rgb332(plain, 2) - grey));
    }
    // Without dithering the mean is off by up to half a step (1/6).
    EXPECT_GT(worst_undithered, 0.1);
  }
}

TEST(OrderedDither, UsesOnlyTheTwoNearestLevels) {
  const ImageRgbaF image = flat_image(16, 16, {0.3f, 0.3f, 0.3f, 1.0f});
  for (uint8_t p : quantize_image_rgb332(image, {Dither::kOrdered, 4})) {
    const int blue = p & 0x3;  // 0.3 lies between levels 0 (0) and 1 (1/3)
    ASSERT_TRUE(blue == 0 || blue == 1);
  }
}

TEST(FloydSteinberg, PreservesTheMeanOfRegions) {
  // A horizontal ramp: every 8×8 block keeps its mean within a small
  // fraction of the 1/3 step, which plain rounding does not.
  const int width = 64, height = 64;
  ImageRgbaF image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = (float(x) + 0.5f) / float(width);
      image.at(x, y) = {v, 1.0f - v, 0.3f, 1.0f};
    }
  const ImageRgba8 diffused =
      expand_rgb332(quantize_image_rgb332(image, {Dither::kFloydSteinberg}), width, height);
  const ImageRgba8 plain = expand_rgb332(quantize_image_rgb332(image), width, height);
  double worst_diffused = 0, worst_plain = 0;
  for (int by = 0; by < height; by += 16) {
    for (int bx = 0; bx < width; bx += 16) {
      double want = 0, got = 0, rounded = 0;
      for (int y = by; y < by + 16; ++y)
        for (int x = bx; x < bx + 16; ++x) {
          want += image.at(x, y).z;
          got += diffused.at(x, y).b / 255.0;
          rounded += plain.at(x, y).b / 255.0;
        }
      worst_diffused = std::max(worst_diffused, std::fabs(got - want) / 256.0);
      worst_plain = std::max(worst_plain, std::fabs(rounded - want) / 256.0);
    }
  }
  EXPECT_LT(worst_diffused, 0.01);
  EXPECT_GT(worst_plain, 0.03);
  // And the whole-image mean of a flat grey.
  const ImageRgbaF grey = flat_image(64, 64, {0.3f, 0.3f, 0.3f, 1.0f});
  const ImageRgba8 out =
      expand_rgb332(quantize_image_rgb332(grey, {Dither::kFloydSteinberg}), 64, 64);
  EXPECT_NEAR(mean_channel(out, 2), 0.3, 0.005);
  EXPECT_NEAR(mean_channel(out, 0), 0.3, 0.005);
}

TEST(FloydSteinberg, NonFinitePixelsDoNotSpread) {
  ImageRgbaF image = flat_image(16, 16, {0.4f, 0.4f, 0.4f, 1.0f});
  ImageRgbaF reference = image;
  image.at(5, 5) = {kNan, kNan, kNan, kNan};
  reference.at(5, 5) = {0.0f, 0.0f, 0.0f, 0.0f};
  image.at(9, 2) = {kInf, -kInf, kInf, kInf};
  reference.at(9, 2) = {1.0f, 0.0f, 1.0f, 1.0f};
  for (Dither method : {Dither::kNone, Dither::kOrdered, Dither::kFloydSteinberg}) {
    EXPECT_EQ(quantize_image_rgba8(image, {method, 4}),
              quantize_image_rgba8(reference, {method, 4}));
    EXPECT_EQ(quantize_image_rgb565(image, {method, 4}),
              quantize_image_rgb565(reference, {method, 4}));
  }
}

TEST(Quantize, ErrorAtMostHalfAStepWithoutDithering) {
  std::mt19937 rng(1976);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    const Vec3 c{unit(rng), unit(rng), unit(rng)};
    const Vec3 c565 = unpack_rgb565(pack_rgb565(c));
    ASSERT_LE(std::fabs(c565.x - c.x), 0.5f / 31.0f + 1e-6f);
    ASSERT_LE(std::fabs(c565.y - c.y), 0.5f / 63.0f + 1e-6f);
    ASSERT_LE(std::fabs(c565.z - c.z), 0.5f / 31.0f + 1e-6f);
    const Vec3 c332 = unpack_rgb332(pack_rgb332(c));
    ASSERT_LE(std::fabs(c332.x - c.x), 0.5f / 7.0f + 1e-6f);
    ASSERT_LE(std::fabs(c332.y - c.y), 0.5f / 7.0f + 1e-6f);
    ASSERT_LE(std::fabs(c332.z - c.z), 0.5f / 3.0f + 1e-6f);
    for (int bits = 1; bits <= 16; ++bits) {
      const uint32_t level = quantize_unorm(c.x, bits);
      ASSERT_LE(level, unorm_max_level(bits));
      ASSERT_LE(std::fabs(dequantize_unorm(level, bits) - c.x),
                0.5f / float(unorm_max_level(bits)) + 1e-6f);
    }
  }
  // With a dithering threshold the error stays below one step.
  for (int i = 0; i < 2000; ++i) {
    const float v = unit(rng), t = unit(rng) * 0.999f;
    ASSERT_LT(std::fabs(dequantize_unorm(quantize_unorm(v, 3, t), 3) - v), 1.0f / 7.0f + 1e-6f);
  }
}

TEST(Quantize, PackAndUnpackRoundTripEveryCode) {
  for (uint32_t code = 0; code < 65536; ++code) {
    ASSERT_EQ(pack_rgb565(unpack_rgb565(uint16_t(code))), code);
  }
  for (uint32_t code = 0; code < 256; ++code) {
    ASSERT_EQ(pack_rgb332(unpack_rgb332(uint8_t(code))), code);
  }
  EXPECT_EQ(pack_rgb565({1.0f, 0.0f, 0.0f}), 0xf800);
  EXPECT_EQ(pack_rgb565({0.0f, 1.0f, 0.0f}), 0x07e0);
  EXPECT_EQ(pack_rgb565({0.0f, 0.0f, 1.0f}), 0x001f);
  EXPECT_EQ(pack_rgb332({1.0f, 0.0f, 0.0f}), 0xe0);
  EXPECT_EQ(pack_rgb332({0.0f, 1.0f, 0.0f}), 0x1c);
  EXPECT_EQ(pack_rgb332({0.0f, 0.0f, 1.0f}), 0x03);
}

TEST(Quantize, ExpandedFormatsMatchTheirLevels) {
  const std::vector<uint16_t> pixels{0xffff, 0x0000, 0x8410};
  const ImageRgba8 image = expand_rgb565(pixels, 3, 1);
  EXPECT_EQ(image.at(0, 0), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(image.at(1, 0), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(image.at(2, 0), (Rgba8{132, 130, 132, 255}));  // 16/31, 32/63, 16/31
  EXPECT_TRUE(expand_rgb565(pixels, 2, 2).empty());        // wrong size
  EXPECT_TRUE(expand_rgb332({}, 0, 0).empty());
}

TEST(DisplayImage, EncodesThenQuantises) {
  ImageRgbaF linear(2, 1);
  linear.at(0, 0) = {0.5f, 0.0f, 1.0f, 0.5f};
  linear.at(1, 0) = {kNan, kInf, -1.0f, 2.0f};
  const ImageRgba8 srgb = display_image(linear, {});
  EXPECT_EQ(srgb.at(0, 0), (Rgba8{188, 0, 255, 128}));  // alpha is not encoded
  EXPECT_EQ(srgb.at(1, 0), (Rgba8{0, 255, 0, 255}));
  DisplayOptions gamma{{TransferCurve::kGamma, 2.0f}, PixelFormat::kRgba8888, {}, {}};
  linear.at(0, 0) = {0.25f, 0.0f, 0.0f, 1.0f};
  EXPECT_EQ(display_image(linear, gamma).at(0, 0).r, 128);
  DisplayOptions rgb565{{TransferCurve::kLinear, 1.0f}, PixelFormat::kRgb565, {}, {}};
  EXPECT_EQ(display_image(linear, rgb565).at(0, 0), (Rgba8{66, 0, 0, 255}));  // 8/31
  EXPECT_TRUE(display_image(ImageRgbaF{}, {}).empty());
}

}  // namespace
}  // namespace candela::raster

namespace candela::raster {
namespace {

TEST(ToneMapping, CurvesMapRadianceIntoTheUnitRange) {
  // Clip is the identity below 1.
  EXPECT_EQ(tone_map({0.25f, 0.5f, 2.0f}, {}), (Vec3{0.25f, 0.5f, 1.0f}));
  // Reinhard: a grey of luminance 1 becomes 1/2, and hue ratios survive.
  const Vec3 grey = tone_map({1, 1, 1}, {ToneCurve::kReinhard, 0.0f});
  EXPECT_NEAR(grey.x, 0.5f, 1e-6);
  const Vec3 warm = tone_map({0.8f, 0.4f, 0.2f}, {ToneCurve::kReinhard, 0.0f});
  EXPECT_NEAR(warm.x / warm.y, 2.0f, 1e-5);
  // Large radiance approaches but never passes 1.
  EXPECT_LE(tone_map({1e6f, 1e6f, 1e6f}, {ToneCurve::kReinhard, 0.0f}).x, 1.0f);
  // ACES fit at 1: 2.54 / 3.16.
  EXPECT_NEAR(tone_map({1, 1, 1}, {ToneCurve::kAces, 0.0f}).x, 2.54f / 3.16f, 1e-5);
  EXPECT_NEAR(tone_map({1e9f, 0, 0}, {ToneCurve::kAces, 0.0f}).x, 1.0f, 0.05f);
  // One stop of exposure doubles the radiance first.
  EXPECT_EQ(tone_map({0.25f, 0, 0}, {ToneCurve::kClip, 1.0f}).x, 0.5f);
  // Bad values stay in range: NaN to 0, +Inf to 1.
  for (ToneCurve curve : {ToneCurve::kClip, ToneCurve::kReinhard, ToneCurve::kAces}) {
    const Vec3 bad = tone_map({NAN, INFINITY, -INFINITY}, {curve, 0.0f});
    for (float v : {bad.x, bad.y, bad.z}) {
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 1.0f);
    }
  }
}

TEST(ToneMapping, DisplayStageAppliesItBeforeTheTransferFunction) {
  ImageRgbaF hdr(2, 1);
  hdr.at(0, 0) = {4, 4, 4, 1};
  hdr.at(1, 0) = {0.5f, 0.5f, 0.5f, 0.5f};
  DisplayOptions options;
  options.transfer = {TransferCurve::kLinear, 1.0f};
  options.tone = {ToneCurve::kReinhard, 0.0f};
  const ImageRgba8 out = display_image(hdr, options);
  EXPECT_EQ(out.at(0, 0).r, 204);  // 4 / 5
  EXPECT_EQ(out.at(1, 0).r, 85);   // 0.5 / 1.5
  EXPECT_EQ(out.at(1, 0).a, 128);  // alpha untouched
}

}  // namespace
}  // namespace candela::raster
