// The accumulation buffer's arithmetic against a brute-force reference in
// 64-bit integers (products truncated toward zero, sums wrapped modulo
// 2^16 as Mesa's GLshort code does), over random operation sequences on an
// RGBA8 colour buffer with a fixed seed; the scissor rectangle and the
// colour mask of GL_RETURN; non-finite values.
#include "pipeline/accum_buffer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace candela::pipeline {
namespace {

constexpr int kWidth = 7, kHeight = 5;

struct Buffers {
  std::vector<uint8_t> color = std::vector<uint8_t>(4 * kWidth * kHeight);
  ColorTarget target{color.data(), kWidth, kHeight, kWidth, true, ColorFormat::kRgba8};
  AccumBuffer accum;
  Buffers() { resize_accum_buffer(accum, kWidth, kHeight); }
};

int64_t wrap16(int64_t v) {
  v &= 0xFFFF;
  return v >= 0x8000 ? v - 0x10000 : v;
}
int64_t truncate_reference(double v) {
  if (!(std::fabs(v) < 2147483648.0)) return 0;
  return wrap16(static_cast<int64_t>(std::trunc(v)));
}

TEST(AccumBufferTest, MatchesABruteForceReference) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<float> value(-2.0f, 2.0f);
  std::uniform_int_distribution<int> byte(0, 255), op(0, 3);
  for (int round = 0; round < 200; ++round) {
    Buffers b;
    std::vector<int64_t> reference(4 * kWidth * kHeight, 0);
    for (int step = 0; step < 6; ++step) {
      for (uint8_t& c : b.color) c = static_cast<uint8_t>(byte(rng));
      const auto accum_op =
          static_cast<AccumOp>(std::array{0, 1, 3, 4}[static_cast<size_t>(op(rng))]);
      const float v = value(rng);
      apply_accum(b.accum, accum_op, v, raster::pixel_rect_of_size(kWidth, kHeight), b.target,
                  {true, true, true, true});
      for (size_t i = 0; i < reference.size(); ++i) {
        const float c = static_cast<float>(b.color[i]) * (1.0f / 255.0f);
        int64_t& r = reference[i];
        switch (accum_op) {
          case AccumOp::kLoad:
            r = truncate_reference(c * (v * 32767.0f));
            break;
          case AccumOp::kAccum:
            r = wrap16(r + truncate_reference(c * (v * 32767.0f)));
            break;
          case AccumOp::kMult:
            r = truncate_reference(static_cast<float>(r) * v);
            break;
          default:
            r = wrap16(r + truncate_reference(v * 32767.0f));
            break;
        }
      }
      for (size_t i = 0; i < reference.size(); ++i)
        ASSERT_EQ(b.accum.values[i], reference[i]) << "round " << round << " step " << step;
    }
  }
}

TEST(AccumBufferTest, ReturnClampsAndKeepsMaskedChannelsOutsideTheRect) {
  Buffers b;
  clear_accum_buffer(b.accum, {1.0f, -1.0f, 0.5f, 0.25f},
                     raster::pixel_rect_of_size(kWidth, kHeight));
  EXPECT_EQ(b.accum.values[0], 32767);
  EXPECT_EQ(b.accum.values[1], -32768);
  EXPECT_EQ(b.accum.values[2], 16383);  // (int(65535 · 0.5) − 1) / 2
  std::fill(b.color.begin(), b.color.end(), uint8_t{9});
  apply_accum(b.accum, AccumOp::kReturn, 2.0f, {1, 1, 3, 2}, b.target, {true, true, false, true});
  const uint8_t* inside = &b.color[4 * (1 * kWidth + 1)];
  EXPECT_EQ(inside[0], 255);                    // 2 · 1 clamped
  EXPECT_EQ(inside[1], 0);                      // 2 · −1 clamped
  EXPECT_EQ(inside[2], 9);                      // masked
  EXPECT_EQ(inside[3], 127);                    // 2 · 8191 / 32767 · 255 = 127.49
  EXPECT_EQ(b.color[4 * (1 * kWidth + 3)], 9);  // x = 3 is outside [1, 3)
  EXPECT_EQ(b.color[0], 9);
}

TEST(AccumBufferTest, NonFiniteValuesGiveZeroNotUndefinedBehaviour) {
  Buffers b;
  std::fill(b.color.begin(), b.color.end(), uint8_t{200});
  const auto all = raster::pixel_rect_of_size(kWidth, kHeight);
  for (float v :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -1e30f}) {
    apply_accum(b.accum, AccumOp::kLoad, v, all, b.target, {true, true, true, true});
    EXPECT_EQ(b.accum.values[0], 0);
    apply_accum(b.accum, AccumOp::kAdd, 0.5f, all, b.target, {true, true, true, true});
    apply_accum(b.accum, AccumOp::kMult, v, all, b.target, {true, true, true, true});
    EXPECT_EQ(b.accum.values[5], 0);
    apply_accum(b.accum, AccumOp::kReturn, v, all, b.target, {true, true, true, true});
  }
}

}  // namespace
}  // namespace candela::pipeline
