// Antialiased points, lines and polygons (smooth_coverage.hpp): the
// coverage of the spec's regions (§3.3.3: a disc of the point size's
// diameter; §3.4.4: a rectangle of the line width along the segment;
// §3.5.6: the polygon itself), as alpha through
// Pipeline::draw: the alphas sum to the region's area, full inside, zero
// and untouched outside.
#include "pipeline/smooth_coverage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pipeline/multisample.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

double alpha_sum(const TestTarget& target) {
  double sum = 0;
  for (int y = 0; y < target.framebuffer.height(); ++y)
    for (int x = 0; x < target.framebuffer.width(); ++x) sum += target.color(x, y).w;
  return sum;
}

TEST(SmoothCoverage, DiscAndRectangleSamples) {
  const SmoothShape disc{false, false, {8.0f, 8.0f}, {}, 3.0f};
  EXPECT_EQ(smooth_coverage(disc, 8, 8), 16);     // inside
  EXPECT_EQ(smooth_coverage(disc, 1, 1), 0);      // outside
  const int edge = smooth_coverage(disc, 10, 7);  // the circle crosses it
  EXPECT_GT(edge, 0);
  EXPECT_LT(edge, 16);
  const SmoothShape line{true, false, {2.0f, 4.0f}, {12.0f, 4.0f}, 1.0f};
  EXPECT_EQ(smooth_coverage(line, 5, 3), 16);
  EXPECT_EQ(smooth_coverage(line, 5, 5), 0);
  EXPECT_EQ(smooth_coverage(line, 12, 3), 0);  // past the end: no caps
}

TEST(SmoothCoverage, SmoothPointCoversItsDisc) {
  TestTarget target(24, 24);
  DrawState state = window_state(24, 24);
  state.point_smooth = true;
  state.point_size = 9.0f;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kPoints, {vertex(11.3f, 12.6f)}, target);
  const double area = M_PI * 4.5 * 4.5;
  EXPECT_NEAR(alpha_sum(target), area, 0.03 * area);
  EXPECT_EQ(target.color(11, 12).w, 1.0f);
  EXPECT_EQ(target.color(11, 18).w, 0.0f);  // 5.9 px above the centre: outside
  EXPECT_GT(target.color(14, 15).w, 0.0f);  // the circle crosses this pixel
  EXPECT_LT(target.color(14, 15).w, 1.0f);
}

TEST(SmoothCoverage, SmoothLineCoversItsRectangle) {
  TestTarget target(48, 32);
  DrawState state = window_state(48, 32);
  state.line_smooth = true;
  state.line_width = 3.0f;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kLines, {vertex(5.2f, 6.1f), vertex(40.7f, 25.3f)},
                target);
  const double length = std::hypot(40.7 - 5.2, 25.3 - 6.1);
  EXPECT_NEAR(alpha_sum(target), 3.0 * length, 0.03 * 3.0 * length);
  // A pixel on the segment's middle is fully covered; far from it, nothing.
  EXPECT_EQ(target.color(22, 15).w, 1.0f);
  EXPECT_EQ(target.color(22, 25).w, 0.0f);
}

TEST(SmoothCoverage, SmoothPolygonCoversItsArea) {
  // Random triangles: the alphas sum to the area within the 1/16 sampling
  // error along the perimeter; pixels far inside are full, pixels more than
  // a pixel outside untouched.
  std::mt19937 random(11);
  std::uniform_real_distribution<float> coordinate(2.0f, 46.0f);
  Pipeline pipeline(1);
  DrawState state = window_state(48, 48);
  state.polygon_smooth = true;
  for (int trial = 0; trial < 20; ++trial) {
    TestTarget target(48, 48);
    const Vec2 a{coordinate(random), coordinate(random)}, b{coordinate(random), coordinate(random)},
        c{coordinate(random), coordinate(random)};
    const double area = std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2.0;
    if (area < 50.0) continue;
    testing::draw(pipeline, state, Primitive::kTriangles,
                  {vertex(a.x, a.y), vertex(b.x, b.y), vertex(c.x, c.y)}, target);
    const double perimeter = std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - b.x, c.y - b.y) +
                             std::hypot(a.x - c.x, a.y - c.y);
    EXPECT_NEAR(alpha_sum(target), area, perimeter / 16.0 + 1.0) << trial;
    // Every lit pixel is within a pixel of the triangle: its square meets
    // the triangle grown by one pixel (a conservative check by the centroid
    // distance is enough here: nothing lights far away).
    const Vec2 centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
    const float reach = std::max({std::hypot(a.x - centroid.x, a.y - centroid.y),
                                  std::hypot(b.x - centroid.x, b.y - centroid.y),
                                  std::hypot(c.x - centroid.x, c.y - centroid.y)}) +
                        1.5f;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x)
        if (target.lit(x, y)) {
          EXPECT_LE(std::hypot(x + 0.5f - centroid.x, y + 0.5f - centroid.y), reach);
        }
  }
}

TEST(SmoothCoverage, SmoothPolygonsSharingAnEdgeSumToFullCoverage) {
  // A quad of two triangles whose diagonal crosses pixels: added with
  // glBlendFunc(GL_SRC_ALPHA, GL_ONE), the two coverages of every pixel on
  // the diagonal sum to one (the 16 sub-samples split exactly), so the
  // inside of the quad is uniformly white.
  TestTarget target(32, 32);
  DrawState state = window_state(32, 32);
  state.polygon_smooth = true;
  state.blend.enabled = true;
  state.blend.src_rgb = state.blend.src_alpha = BlendFactor::kSrcAlpha;
  state.blend.dst_rgb = state.blend.dst_alpha = BlendFactor::kOne;
  Pipeline pipeline(1);
  testing::draw(
      pipeline, state, Primitive::kQuads,
      {vertex(3.3f, 2.7f), vertex(29.1f, 4.2f), vertex(27.6f, 28.9f), vertex(2.2f, 26.4f)}, target);
  for (int y = 6; y < 24; ++y)
    for (int x = 6; x < 24; ++x) EXPECT_NEAR(target.red(x, y), 255, 1) << x << " " << y;
  EXPECT_EQ(target.red(0, 0), 0);
}

TEST(SmoothCoverage, MultisamplingIgnoresPolygonSmooth) {
  TestTarget target(8, 8);
  SampleBuffers samples;
  samples.resize(target.framebuffer, 4);
  target.framebuffer.samples = &samples;
  DrawState state = window_state(8, 8);
  state.polygon_smooth = true;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles, {vertex(0, 0), vertex(8, 0), vertex(0, 8)},
                target);
  EXPECT_EQ(target.color(1, 1).w, 1.0f);
}

TEST(SmoothCoverage, DegenerateAndHugeInputsDrawNothingWrong) {
  TestTarget target(16, 16);
  DrawState state = window_state(16, 16);
  state.line_smooth = state.point_smooth = true;
  state.line_width = 2.0f;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kLines, {vertex(5, 5), vertex(5, 5)}, target);
  EXPECT_EQ(alpha_sum(target), 0.0);
  testing::draw(pipeline, state, Primitive::kLines, {vertex(-1e30f, 5), vertex(1e30f, 5)}, target);
  testing::draw(pipeline, state, Primitive::kPoints, {vertex(NAN, 5)}, target);
  state.point_size = 1e30f;
  testing::draw(pipeline, state, Primitive::kPoints, {vertex(8, 8)}, target);
  SUCCEED();
}

}  // namespace
}  // namespace candela::pipeline
