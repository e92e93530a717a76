// The colour layouts of pipeline/framebuffer: the 16-bit and 3-channel
// float layouts (their bytes, the fragments' and the clear's rounding, as
// OSMesa probes of llvmpipe found them), and which path a clear takes.
#include "pipeline/framebuffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;

std::array<uint16_t, 4> shorts_at(const TestTarget& t, int x, int y) {
  std::array<uint16_t, 4> v{};
  const int bpp = bytes_per_pixel(t.framebuffer.color.format);
  const int width = t.framebuffer.color.width;
  std::memcpy(v.data(), t.memory.data() + static_cast<size_t>((y * width + x) * bpp),
              static_cast<size_t>(bpp));
  return v;
}

std::array<float, 4> floats_at(const TestTarget& t, int x, int y) {
  std::array<float, 4> v{};
  const int bpp = bytes_per_pixel(t.framebuffer.color.format);
  const int width = t.framebuffer.color.width;
  std::memcpy(v.data(), t.memory.data() + static_cast<size_t>((y * width + x) * bpp),
              static_cast<size_t>(bpp));
  return v;
}

ClearRequest color_clear(Vec4 value, raster::PixelRect rect) {
  ClearRequest r;
  r.color = true;
  r.color_value = value;
  r.rect = rect;
  return r;
}

SpanColors constant_colors(Vec4 c) {
  SpanColors colors;
  colors.r.fill(c.x), colors.g.fill(c.y), colors.b.fill(c.z), colors.a.fill(c.w);
  return colors;
}

TEST(FramebufferTest, WideLayoutsSizesAndChannelBits) {
  EXPECT_EQ(bytes_per_pixel(ColorFormat::kRgba16), 8);
  EXPECT_EQ(bytes_per_pixel(ColorFormat::kRgb16), 6);
  EXPECT_EQ(bytes_per_pixel(ColorFormat::kRgbFloat), 12);
  EXPECT_EQ(color_channel_bits(ColorFormat::kRgba16), (std::array<int, 4>{16, 16, 16, 16}));
  EXPECT_EQ(color_channel_bits(ColorFormat::kRgb16), (std::array<int, 4>{16, 16, 16, 0}));
  EXPECT_EQ(color_channel_bits(ColorFormat::kRgbFloat), (std::array<int, 4>{32, 32, 32, 0}));
  EXPECT_TRUE(is_float_format(ColorFormat::kRgbFloat));
  EXPECT_TRUE(is_float_format(ColorFormat::kRgbaFloat));
  EXPECT_FALSE(is_float_format(ColorFormat::kRgba16));
}

// Values an OSMesa RGBA/GL_UNSIGNED_SHORT buffer holds after
// glClear(0.1, 0.2, 0.3, 0.4) (whole buffer) and after a point of colour
// (0.3, 0.6, 0.9, 0.7): 0.3 is 19661 cleared but 19660 drawn.
TEST(FramebufferTest, SixteenBitClearAndFragmentsRoundAsLlvmpipe) {
  TestTarget t(4, 2, 0, ColorFormat::kRgba16);
  clear_framebuffer(t.framebuffer, color_clear({0.1f, 0.2f, 0.3f, 0.4f}, t.framebuffer.bounds()));
  EXPECT_EQ(shorts_at(t, 3, 1), (std::array<uint16_t, 4>{6554, 13107, 19661, 26214}));
  const ColorSpanWriter write = color_span_writer(ColorFormat::kRgba16, {true, true, true, true});
  write(t.framebuffer.color, 0, 0, 4, 0b0010, constant_colors({0.3f, 0.6f, 0.9f, 0.7f}),
        {true, true, true, true});
  EXPECT_EQ(shorts_at(t, 1, 0), (std::array<uint16_t, 4>{19660, 39321, 58982, 45874}));
  EXPECT_EQ(shorts_at(t, 0, 0), (std::array<uint16_t, 4>{6554, 13107, 19661, 26214}));
  EXPECT_EQ(shorts_at(t, 2, 0), (std::array<uint16_t, 4>{6554, 13107, 19661, 26214}));
  // Read back times the reciprocal of 65535, as Mesa's unpacking.
  EXPECT_EQ(t.color(1, 0).x, 19660.0f * (1.0f / 65535.0f));
  EXPECT_EQ(t.color(3, 1).w, 26214.0f * (1.0f / 65535.0f));
}

// The whole-buffer clear rounds (int)(c · 65535 + 0.5) in float; the
// fragments round as float_to_unorm. Random values and exact ties.
TEST(FramebufferTest, SixteenBitClearRoundingMatchesItsFormulaOnRandomValues) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> integer(0, 65534);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  TestTarget t(2, 1, 0, ColorFormat::kRgb16);
  int differ = 0;
  for (int i = 0; i < 2000; ++i) {
    const float v =
        i % 2 ? unit(rng) : (static_cast<float>(integer(rng)) + 0.5f) / 65535.0f;  // ties
    clear_framebuffer(t.framebuffer, color_clear({v, v, v, 1}, t.framebuffer.bounds()));
    const auto expected = static_cast<uint16_t>(v * 65535.0f + 0.5f);
    ASSERT_EQ(shorts_at(t, 1, 0)[0], expected) << v;
    differ += expected != float_to_unorm(v, 16);
  }
  EXPECT_GT(differ, 100);  // the two roundings really are different paths
}

// A scissored or masked clear is a quad of fragments in Mesa: fragment
// rounding, masked channels kept (565: 8-bit rounding truncated).
TEST(FramebufferTest, PartialClearsConvertAsFragments) {
  TestTarget t(4, 4, 0, ColorFormat::kRgba16);
  clear_framebuffer(t.framebuffer, color_clear({0, 0, 0, 0}, t.framebuffer.bounds()));
  clear_framebuffer(t.framebuffer, color_clear({0.3f, 0.3f, 0.3f, 0.3f}, {1, 1, 3, 3}));
  EXPECT_EQ(shorts_at(t, 1, 1)[0], 19660);  // whole-buffer clear gives 19661
  EXPECT_EQ(shorts_at(t, 2, 2)[3], 19660);
  EXPECT_EQ(shorts_at(t, 0, 0)[0], 0);
  EXPECT_EQ(shorts_at(t, 3, 3)[0], 0);
  ClearRequest masked = color_clear({0.9f, 0.9f, 0.9f, 0.9f}, t.framebuffer.bounds());
  masked.color_mask = {true, false, true, false};
  clear_framebuffer(t.framebuffer, masked);
  EXPECT_EQ(shorts_at(t, 2, 2), (std::array<uint16_t, 4>{58982, 19660, 58982, 19660}));
  EXPECT_EQ(shorts_at(t, 0, 0), (std::array<uint16_t, 4>{58982, 0, 58982, 0}));

  TestTarget rgb565(3, 3, 0, ColorFormat::kRgb565);
  // A red value the two 565 roundings disagree on (found, not guessed).
  float separating = -1.0f;
  for (int i = 0; i <= 1000 && separating < 0; ++i) {
    const float v = static_cast<float>(i) / 1000.0f;
    if (float_to_unorm(v, 5) != (float_to_unorm(v, 8) >> 3)) separating = v;
  }
  ASSERT_GE(separating, 0.0f);
  clear_framebuffer(rgb565.framebuffer,
                    color_clear({separating, 0, 0, 1}, rgb565.framebuffer.bounds()));
  clear_framebuffer(rgb565.framebuffer, color_clear({separating, 0, 0, 1}, {1, 1, 2, 2}));
  EXPECT_EQ(shorts_at(rgb565, 0, 0)[0] >> 11, static_cast<int>(float_to_unorm(separating, 5)));
  EXPECT_EQ(shorts_at(rgb565, 1, 1)[0] >> 11, static_cast<int>(float_to_unorm(separating, 8) >> 3));
}

// A channel the layout lacks does not make a clear partial; a scissor box
// covering the buffer is the whole buffer.
TEST(FramebufferTest, MaskOfAnAbsentChannelStillClearsWhole) {
  TestTarget t(2, 2, 0, ColorFormat::kRgb16);
  ClearRequest r = color_clear({0.3f, 0.3f, 0.3f, 0.3f}, t.framebuffer.bounds());
  r.color_mask = {true, true, true, false};
  clear_framebuffer(t.framebuffer, r);
  EXPECT_EQ(shorts_at(t, 1, 1)[0], 19661);  // the clear's rounding
}

TEST(FramebufferTest, RgbFloatStoresThreeFloatsAndReadsAlphaOne) {
  TestTarget t(3, 2, 0, ColorFormat::kRgbFloat);
  // Clears of float buffers are not clamped (the GL layer passes the value).
  clear_framebuffer(t.framebuffer, color_clear({1.5f, -0.25f, 0.3f, 0.7f}, t.framebuffer.bounds()));
  EXPECT_EQ(floats_at(t, 2, 1)[0], 1.5f);
  EXPECT_EQ(floats_at(t, 2, 1)[1], -0.25f);
  EXPECT_EQ(floats_at(t, 2, 1)[2], 0.3f);
  EXPECT_EQ(t.color(2, 1).w, 1.0f);
  const ColorSpanWriter write =
      color_span_writer(ColorFormat::kRgbFloat, {false, true, true, true});
  write(t.framebuffer.color, 0, 0, 3, 0b101, constant_colors({0.1f, 0.2f, 0.4f, 0.8f}),
        {false, true, true, true});
  EXPECT_EQ(t.color(0, 0), (Vec4{1.5f, 0.2f, 0.4f, 1.0f}));    // red masked
  EXPECT_EQ(t.color(1, 0), (Vec4{1.5f, -0.25f, 0.3f, 1.0f}));  // not covered
  EXPECT_EQ(t.color(2, 0), (Vec4{1.5f, 0.2f, 0.4f, 1.0f}));
}

// 64-pixel spans, rows longer than the width, y down: every byte a
// 16-bit or float-RGB writer touches is the covered pixel's.
TEST(FramebufferTest, WideWritersTouchOnlyCoveredPixels) {
  for (ColorFormat format : {ColorFormat::kRgba16, ColorFormat::kRgb16, ColorFormat::kRgbFloat})
    for (bool all : {true, false}) {
      TestTarget t(70, 3, 0, format, 75, false);
      const std::array<bool, 4> mask{true, all, true, true};
      const ColorSpanWriter write = color_span_writer(format, mask);
      const uint64_t coverage = (uint64_t{1} << 63) | 1u;
      write(t.framebuffer.color, 1, 3, 64, coverage, constant_colors({1, 1, 1, 1}), mask);
      const int bpp = bytes_per_pixel(format);
      for (size_t i = 0; i < t.memory.size(); ++i) {
        if (t.memory[i] == 0) continue;
        const int pixel = static_cast<int>(i) / bpp;
        EXPECT_TRUE(pixel == 75 * 1 + 3 || pixel == 75 * 1 + 66) << i;
      }
      EXPECT_EQ(t.color(3, 1).x, 1.0f);
      EXPECT_EQ(t.color(66, 1).z, 1.0f);
      EXPECT_EQ(t.color(66, 1).y, all ? 1.0f : 0.0f);
      EXPECT_EQ(t.color(4, 1).x, 0.0f);
    }
}

// NaN and infinities never crash; 16-bit layouts clamp them (NaN to 0).
TEST(FramebufferTest, SixteenBitLayoutsClampNanAndInfinity) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  TestTarget t(2, 1, 0, ColorFormat::kRgba16);
  clear_framebuffer(t.framebuffer, color_clear({nan, inf, -inf, 0.5f}, t.framebuffer.bounds()));
  EXPECT_EQ(shorts_at(t, 0, 0), (std::array<uint16_t, 4>{0, 65535, 0, 32768}));
  const ColorSpanWriter write = color_span_writer(ColorFormat::kRgba16, {true, true, true, true});
  write(t.framebuffer.color, 0, 0, 2, 0b10, constant_colors({inf, nan, 2.0f, -1.0f}),
        {true, true, true, true});
  EXPECT_EQ(shorts_at(t, 1, 0), (std::array<uint16_t, 4>{65535, 0, 65535, 0}));
}

}  // namespace
}  // namespace candela::pipeline
