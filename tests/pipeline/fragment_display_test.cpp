// The display stage of the fragment pipeline (fragment_display.hpp): sRGB
// encoding of writes and linear blending on sRGB buffers, and ordered
// dithering to the buffer's bits (a flat colour between two levels averages
// to itself, where rounding bands).
#include "pipeline/fragment_display.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "pipeline_test_util.hpp"
#include "raster/display.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

// The axis-aligned quad [x0, x1] × [y0, y1] in one colour.
std::vector<VertexInput> quad(float x0, float y0, float x1, float y1, Vec4 color) {
  return {vertex(x0, y0, 0, color), vertex(x1, y0, 0, color), vertex(x1, y1, 0, color),
          vertex(x0, y1, 0, color)};
}

TEST(FragmentDisplay, SrgbRoundTripsAndLeavesAlpha) {
  for (float v : {0.0f, 0.001f, 0.2f, 0.5f, 0.7f, 1.0f}) {
    const Vec4 encoded = encode_srgb_color({v, v, v, v});
    EXPECT_FLOAT_EQ(encoded.x, raster::srgb_encode(v));
    EXPECT_EQ(encoded.w, v);
    EXPECT_NEAR(decode_srgb_color(encoded).x, v, 1e-6f);
  }
}

TEST(FragmentDisplay, SrgbBuffersStoreEncodedColoursAndBlendInLinear) {
  // Mesa through an sRGB framebuffer object: (0.2, 0.7, 1) is stored as
  // (124, 218, 255); red at alpha 0.5 over an sRGB 188 (linear 0.5) gives
  // red 225 and green 137.
  TestTarget target(4, 1);
  target.framebuffer.color.srgb = true;
  DrawState state = window_state(4, 1);
  state.framebuffer_srgb = true;
  Pipeline pipeline(1);
  const Vec4 blue{0.2f, 0.7f, 1.0f, 1.0f};
  testing::draw(pipeline, state, Primitive::kQuads, quad(0, 0, 1, 1, blue), target);
  EXPECT_EQ(target.memory[0], 124);
  EXPECT_EQ(target.memory[1], 218);
  EXPECT_EQ(target.memory[2], 255);
  target.memory[4] = target.memory[5] = target.memory[6] = 188;
  state.blend.enabled = true;
  state.blend.src_rgb = state.blend.src_alpha = BlendFactor::kSrcAlpha;
  state.blend.dst_rgb = state.blend.dst_alpha = BlendFactor::kOneMinusSrcAlpha;
  const Vec4 red{1, 0, 0, 0.5f};
  testing::draw(pipeline, state, Primitive::kQuads, quad(1, 0, 2, 1, red), target);
  EXPECT_EQ(target.memory[4], 225);
  EXPECT_EQ(target.memory[5], 137);
  // GL_FRAMEBUFFER_SRGB off: stored as given.
  state.blend.enabled = false;
  state.framebuffer_srgb = false;
  const Vec4 grey{0.5f, 0.5f, 0.5f, 1};
  testing::draw(pipeline, state, Primitive::kQuads, quad(2, 0, 3, 1, grey), target);
  EXPECT_EQ(target.memory[8], 128);
}

TEST(FragmentDisplay, DitherAveragesAFlatColourToItself) {
  // 0.4 in a 5-bit channel lies between levels 12 and 13 (12.4): rounding
  // stores 12 everywhere (−0.4 of a level off); the 4 × 4 Bayer dither uses
  // 13 in 0.4 of the pixels, so a tile's mean is 12.4 to within 1/16.
  for (bool dither : {false, true}) {
    TestTarget target(16, 16, 0, ColorFormat::kRgb565);
    target.framebuffer.color.dither = dither;
    DrawState state = window_state(16, 16);
    Pipeline pipeline(1);
    const Vec4 c{0.4f, 0.4f, 0.4f, 1};
    testing::draw(pipeline, state, Primitive::kQuads, quad(0, 0, 16, 16, c), target);
    double sum = 0;
    std::set<int> levels;
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const int level = static_cast<int>(std::lround(target.color(x, y).x * 31.0f));
        levels.insert(level);
        sum += level;
      }
    const double mean = sum / 256.0;
    if (dither) {
      EXPECT_NEAR(mean, 0.4 * 31.0, 1.0 / 16.0);
      EXPECT_EQ(levels, (std::set<int>{12, 13}));
    } else {
      EXPECT_EQ(levels, std::set<int>{12});
    }
  }
}

TEST(FragmentDisplay, DitherNeedsGlDitherAndLeavesFloatBuffersAlone) {
  TestTarget target(8, 8, 0, ColorFormat::kRgb565);
  target.framebuffer.color.dither = true;
  DrawState state = window_state(8, 8);
  state.dither = false;
  Pipeline pipeline(1);
  const Vec4 c{0.4f, 0.4f, 0.4f, 1};
  const std::vector<VertexInput> square = quad(0, 0, 8, 8, c);
  testing::draw(pipeline, state, Primitive::kQuads, square, target);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(std::lround(target.color(x, 3).x * 31.0f), 12);
  TestTarget floats(8, 8, 0, ColorFormat::kRgbaFloat);
  floats.framebuffer.color.dither = true;
  state.dither = true;
  testing::draw(pipeline, state, Primitive::kQuads, square, floats);
  EXPECT_FLOAT_EQ(floats.color(5, 5).x, 0.4f);
}

}  // namespace
}  // namespace candela::pipeline
