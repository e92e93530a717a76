// Antialiased points and lines (smooth_coverage.hpp): the coverage of the
// spec's regions (§3.3.3: a disc of the point size's diameter; §3.4.4: a
// rectangle of the line width along the segment), as alpha through
// Pipeline::draw: the alphas sum to the region's area, full inside, zero
// and untouched outside.
#include "pipeline/smooth_coverage.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
