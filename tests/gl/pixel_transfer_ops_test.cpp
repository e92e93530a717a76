// The pixel transfer operations (gl/pixel_transfer_ops.cpp) against the
// spec's formulas (§3.6.5) written out per component: scale and bias, the
// RGBA lookup at round(c · (size − 1)), index shift and offset with the
// I_TO_* masks, depth scale and bias, stencil shift, offset and lookup in
// 32 and 8 bits, and the final clamp (NaN to 0).
#include "gl/pixel_transfer_ops.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace candela::gl {
namespace {

PixelMap make_map(std::vector<float> values) {
  PixelMap map;
  map.size = static_cast<int>(values.size());
  for (size_t i = 0; i < values.size(); ++i) map.values[i] = values[i];
  return map;
}

float clamp01(float v) {
  return std::isnan(v) ? 0.0f : std::fmin(std::fmax(v, 0.0f), 1.0f);
}

TEST(PixelTransferOps, TheInitialStateIsTheIdentity) {
  const PixelTransferState s;
  EXPECT_TRUE(color_transfer_is_identity(s));
  EXPECT_TRUE(depth_transfer_is_identity(s));
  EXPECT_TRUE(stencil_transfer_is_identity(s));
  PixelTransferState t;
  t.bias[3] = 0.5f;
  EXPECT_FALSE(color_transfer_is_identity(t));
  t = {};
  t.map_color = true;
  EXPECT_FALSE(color_transfer_is_identity(t));
  EXPECT_TRUE(depth_transfer_is_identity(t));
  t = {};
  t.index_offset = 1;
  EXPECT_FALSE(stencil_transfer_is_identity(t));
  EXPECT_TRUE(color_transfer_is_identity(t));
}

TEST(PixelTransferOps, ScaleAndBiasThenClamp) {
  PixelTransferState s;
  s.scale = {0.5f, 2.0f, -1.0f, 1.0f};
  s.bias = {0.25f, -0.5f, 1.0f, 0.0f};
  std::vector<Vec4> colors{
      {0.5f, 0.5f, 0.5f, 0.5f}, {1.5f, -1.0f, 0.25f, 2.0f}, {std::nanf(""), 0.9f, -3.0f, -0.1f}};
  const std::vector<Vec4> input = colors;
  transfer_colors(s, colors);
  for (size_t i = 0; i < colors.size(); ++i)
    for (int k = 0; k < 4; ++k)
      EXPECT_FLOAT_EQ(colors[i][k], clamp01(input[i][k] * s.scale[static_cast<size_t>(k)] +
                                            s.bias[static_cast<size_t>(k)]))
          << "pixel " << i << " component " << k;
  // The identity still clamps (the final conversion, §3.6.5 last step).
  std::vector<Vec4> raw{{-0.5f, 1.5f, std::nanf(""), 0.5f}};
  transfer_colors(PixelTransferState{}, raw);
  EXPECT_EQ(raw[0], (Vec4{0.0f, 1.0f, 0.0f, 0.5f}));
}

TEST(PixelTransferOps, ColorLookupRoundsToTheNearestEntry) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int size : {1, 2, 3, 8, 255, 256}) {
    PixelTransferState s;
    s.map_color = true;
    s.scale = {1.5f, 1.0f, 1.0f, 1.0f};
    s.bias = {-0.25f, 0.0f, 0.0f, 0.0f};
    for (size_t m = 6; m < 10; ++m) {
      std::vector<float> values(static_cast<size_t>(size));
      for (float& v : values) v = unit(rng);
      s.maps[m] = make_map(values);
    }
    std::vector<Vec4> colors(200);
    for (Vec4& c : colors) c = {unit(rng) * 1.2f - 0.1f, unit(rng), unit(rng), unit(rng)};
    const std::vector<Vec4> input = colors;
    transfer_colors(s, colors);
    for (size_t i = 0; i < colors.size(); ++i)
      for (int k = 0; k < 4; ++k) {
        const float scaled =
            clamp01(input[i][k] * s.scale[static_cast<size_t>(k)] + s.bias[static_cast<size_t>(k)]);
        // §3.6.5: the component times (size − 1), rounded (ties to even, as Mesa).
        const auto index = static_cast<size_t>(std::nearbyint(scaled * float(size - 1)));
        EXPECT_EQ(colors[i][k], s.maps[6 + static_cast<size_t>(k)].values[index])
            << "size " << size << " pixel " << i << " component " << k;
      }
  }
  // An exact half rounds to the even entry: 0.5 · 2 = 1 of 3 entries, 0.5 · 1 = 0.5 → 0.
  PixelTransferState s;
  s.map_color = true;
  s.maps[6] = make_map({0.1f, 0.9f});
  std::vector<Vec4> half{{0.5f, 0, 0, 0}};
  transfer_colors(s, half);
  EXPECT_FLOAT_EQ(half[0].x, 0.1f);
}

TEST(PixelTransferOps, IndicesShiftOffsetAndMask) {
  PixelTransferState s;
  s.maps[2] = make_map({0.0f, 0.25f, 0.5f, 0.75f});  // I_TO_R
  s.maps[3] = make_map({1.0f, 0.0f});                // I_TO_G
  s.maps[4] = make_map({0.125f});                    // I_TO_B
  std::vector<float> alpha(256);
  for (size_t i = 0; i < alpha.size(); ++i) alpha[i] = float(i) / 255.0f;
  s.maps[5] = make_map(alpha);  // I_TO_A
  for (int shift : {0, 2, -1, -40, 40})
    for (int offset : {0, 3, -5}) {
      s.index_shift = shift;
      s.index_offset = offset;
      const std::vector<uint32_t> indices{0, 1, 2, 7, 200, 0xFFFFFFFFu};
      std::vector<Vec4> colors(indices.size());
      indices_to_colors(s, indices, colors);
      for (size_t i = 0; i < indices.size(); ++i) {
        uint64_t shifted = indices[i];
        if (shift >= 32 || shift <= -32)
          shifted = 0;
        else if (shift > 0)
          shifted = (shifted << shift) & 0xFFFFFFFFu;
        else
          shifted >>= -shift;
        const auto index = static_cast<uint32_t>(shifted + static_cast<uint32_t>(offset));
        EXPECT_EQ(shift_and_offset(indices[i], shift, offset), index);
        EXPECT_EQ(colors[i], (Vec4{s.maps[2].values[index & 3], s.maps[3].values[index & 1], 0.125f,
                                   alpha[index & 255]}))
            << "shift " << shift << " offset " << offset << " index " << indices[i];
      }
    }
}

TEST(PixelTransferOps, DepthScaleBiasAndClamp) {
  PixelTransferState s;
  s.depth_scale = 0.5f;
  s.depth_bias = 0.3f;
  std::vector<float> depths{0.0f, 0.5f, 1.0f, 2.0f, -1.0f, std::nanf("")};
  transfer_depths(s, depths);
  EXPECT_EQ(depths, (std::vector<float>{0.3f, 0.55f, 0.8f, 1.0f, 0.0f, 0.0f}));
  std::vector<float> raw{-0.5f, 0.25f, 1.5f};
  transfer_depths(PixelTransferState{}, raw);
  EXPECT_EQ(raw, (std::vector<float>{0.0f, 0.25f, 1.0f}));
}

TEST(PixelTransferOps, StencilIndicesIn32And8Bits) {
  PixelTransferState s;
  s.index_shift = 1;
  s.index_offset = -5;
  std::vector<uint32_t> wide{1, 200, 127, 255};
  std::vector<uint32_t> narrow = wide;
  transfer_stencil(s, wide);
  EXPECT_EQ(wide, (std::vector<uint32_t>{0xFFFFFFFDu, 395, 249, 505}));
  transfer_stencil(s, narrow, 8);  // Mesa's 8-bit reads (pixel_maps_state.c)
  EXPECT_EQ(narrow, (std::vector<uint32_t>{253, 139, 249, 249}));
  s.map_stencil = true;
  s.maps[1] = make_map({10, 20, 30, 40});
  narrow = {1, 200, 127, 255};
  transfer_stencil(s, narrow, 8);
  EXPECT_EQ(narrow, (std::vector<uint32_t>{20, 40, 20, 20}));
  // Map entries truncated toward zero, then kept to the bits: −1 → 255, 300 → 44.
  s.index_shift = 0;
  s.index_offset = 0;
  s.maps[1] = make_map({-1.0f, 300.0f});
  narrow = {0, 1};
  transfer_stencil(s, narrow, 8);
  EXPECT_EQ(narrow, (std::vector<uint32_t>{255, 44}));
  wide = {0, 1};
  transfer_stencil(s, wide);
  EXPECT_EQ(wide, (std::vector<uint32_t>{0xFFFFFFFFu, 300}));
  s.maps[1] = make_map({std::numeric_limits<float>::infinity(), std::nanf("")});
  wide = {0, 1};
  transfer_stencil(s, wide);
  EXPECT_EQ(wide, (std::vector<uint32_t>{0, 0}));
}

}  // namespace
}  // namespace candela::gl
