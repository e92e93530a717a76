// Lines and points through Pipeline::draw: the diamond-exit pixels of
// simple lines, wide lines, stipple, point sizes, and llvmpipe pixels.
#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

std::set<std::pair<int, int>> lit_pixels(const TestTarget& t) {
  std::set<std::pair<int, int>> s;
  for (int y = 0; y < t.framebuffer.height(); ++y)
    for (int x = 0; x < t.framebuffer.width(); ++x)
      if (t.lit(x, y)) s.insert({x, y});
  return s;
}

std::set<std::pair<int, int>> draw_line(float x1, float y1, float x2, float y2, float width = 1,
                                        LineStipple stipple = {}) {
  TestTarget target(64, 64);
  DrawState state = window_state(64, 64);
  state.line_width = width;
  state.line_stipple = stipple;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kLines, {vertex(x1, y1), vertex(x2, y2)}, target);
  return lit_pixels(target);
}

// A horizontal line between pixel centres covers the start pixel and not
// the end pixel (§3.4.1: the end's diamond is not exited).
TEST(LineTest, HorizontalAndVerticalLinesOmitTheLastPixel) {
  std::set<std::pair<int, int>> expected;
  for (int x = 2; x < 10; ++x) expected.insert({x, 5});
  EXPECT_EQ(draw_line(2.5f, 5.5f, 10.5f, 5.5f), expected);
  expected.clear();
  for (int y = 3; y < 9; ++y) expected.insert({7, y});
  EXPECT_EQ(draw_line(7.5f, 3.5f, 7.5f, 9.5f), expected);
}

TEST(LineTest, OnePixelPerColumnForXMajorLines) {
  const auto pixels = draw_line(1.5f, 1.5f, 41.5f, 17.5f);
  std::set<int> columns;
  for (const auto& [x, y] : pixels) columns.insert(x);
  EXPECT_EQ(pixels.size(), 40u);
  EXPECT_EQ(columns.size(), 40u);
}

// Pixels llvmpipe (Mesa 22.3) lit for lines in a 64×64 glOrtho(0, 64, 0, 64)
// window, recorded by probe: window pixel indices y·64 + x.
TEST(LineTest, MatchesLlvmpipeDiamondExit) {
  struct Case {
    float x1, y1, x2, y2, width;
    std::vector<int> pixels;
  };
  const Case cases[] = {
      {59.625f, 1, 61.625f, 1, 1, {60, 61}},
      {32, 15, 28.5f, 45, 1, {991,  1055, 1119, 1183, 1247, 1311, 1375, 1439, 1503, 1566,
                              1630, 1694, 1758, 1822, 1886, 1950, 2014, 2077, 2141, 2205,
                              2269, 2333, 2397, 2461, 2525, 2589, 2652, 2716, 2780, 2844}},
  };
  for (const Case& c : cases) {
    std::set<std::pair<int, int>> expected;
    for (int p : c.pixels) expected.insert({p % 64, p / 64});
    EXPECT_EQ(draw_line(c.x1, c.y1, c.x2, c.y2, c.width), expected);
  }
}

TEST(LineTest, WideLinesCoverRoundedWidthAcrossTheMinorAxis) {
  const auto pixels = draw_line(2.5f, 10.5f, 30.5f, 10.5f, 3.0f);
  EXPECT_EQ(pixels.size(), 28u * 3u);
  EXPECT_TRUE(pixels.count({5, 9}) && pixels.count({5, 10}) && pixels.count({5, 11}));
  EXPECT_EQ(draw_line(2.5f, 10.5f, 30.5f, 10.5f, 2.6f), pixels);
}

TEST(LineTest, StippleDrawsThePatternAlongTheMajorAxis) {
  // Pattern 0x00FF, factor 2: 16 pixels on, 16 off, from the start.
  const auto pixels = draw_line(0.5f, 3.5f, 60.5f, 3.5f, 1, {true, 2, 0x00FF});
  for (int x = 0; x < 60; ++x) EXPECT_EQ(pixels.count({x, 3}) == 1, (x / 16) % 2 == 0) << x;
}

TEST(LineTest, StippleContinuesAlongAStripAndRestartsPerBegin) {
  TestTarget target(64, 8);
  DrawState state = window_state(64, 8);
  state.line_stipple = {true, 1, 0x0F0F};  // 4 on, 4 off
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kLineStrip,
                {vertex(0.5f, 2.5f), vertex(6.5f, 2.5f), vertex(20.5f, 2.5f)}, target);
  for (int x = 0; x < 20; ++x) EXPECT_EQ(target.lit(x, 2), (x / 4) % 2 == 0) << x;
}

TEST(PointTest, SizesRoundAndCentreAsTheSpecSays) {
  struct Case {
    float x, y, size;
    int x0, y0, width;
  };
  const Case cases[] = {
      {5.5f, 5.5f, 1, 5, 5, 1},    {5.9f, 5.1f, 1, 5, 5, 1},    {5.5f, 5.5f, 3, 4, 4, 3},
      {5.2f, 5.7f, 2, 4, 5, 2},    {5.7f, 5.2f, 2, 5, 4, 2},    {8.0f, 8.0f, 4, 6, 6, 4},
      {5.5f, 5.5f, 0.1f, 5, 5, 1}, {5.5f, 5.5f, 2.5f, 5, 5, 2}, {5.5f, 5.5f, 2.51f, 4, 4, 3}};
  for (const Case& c : cases) {
    TestTarget target(16, 16);
    DrawState state = window_state(16, 16);
    state.point_size = c.size;
    Pipeline pipeline(1);
    testing::draw(pipeline, state, Primitive::kPoints, {vertex(c.x, c.y)}, target);
    std::set<std::pair<int, int>> expected;
    for (int y = c.y0; y < c.y0 + c.width; ++y)
      for (int x = c.x0; x < c.x0 + c.width; ++x) expected.insert({x, y});
    EXPECT_EQ(lit_pixels(target), expected) << c.x << "," << c.y << " size " << c.size;
  }
}

TEST(PointTest, ClippedByCentreOnly) {
  TestTarget target(16, 16);
  DrawState state = window_state(16, 16);
  state.point_size = 5;
  Pipeline pipeline(1);
  // Centre inside near the edge: drawn partly; centre outside: not at all.
  testing::draw(pipeline, state, Primitive::kPoints, {vertex(0.5f, 8.5f), vertex(-0.5f, 2.5f)},
                target);
  EXPECT_TRUE(target.lit(0, 8));
  EXPECT_TRUE(target.lit(2, 8));
  EXPECT_FALSE(target.lit(0, 2));
}

}  // namespace
}  // namespace candela::pipeline

namespace candela::pipeline {
namespace {

TEST(LineTest, AbsurdWidthsSizesAndViewportsDoNotCrash) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (float size : {nan, 1e30f, -5.0f, 0.0f, 2000.0f}) {
    testing::TestTarget target(16, 16);
    DrawState state = testing::window_state(16, 16);
    state.line_width = size;
    state.point_size = size;
    Pipeline pipeline(1);
    testing::draw(pipeline, state, Primitive::kLines,
                  {testing::vertex(1.5f, 1.5f), testing::vertex(14.5f, 9.5f)}, target);
    testing::draw(pipeline, state, Primitive::kPoints, {testing::vertex(7.5f, 7.5f)}, target);
    EXPECT_TRUE(target.lit(7, 7)) << size;
  }
  testing::TestTarget target(16, 16);
  DrawState state = testing::window_state(16, 16);
  state.viewport = {-2000000000, 5, 2000000000, 16, 0, 1};
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kLines,
                {testing::vertex(1.5f, 1.5f), testing::vertex(14.5f, 9.5f)}, target);
  testing::draw(pipeline, state, Primitive::kTriangles,
                {testing::vertex(1.5f, 1.5f), testing::vertex(14.5f, 9.5f), testing::vertex(3, 12)},
                target);
  SUCCEED();
}

}  // namespace
}  // namespace candela::pipeline
