// Tests for the traced triangle traversal (raster/triangle_trace.hpp): the
// trace reports the same pixels as the fast traversal and one tile-level
// step per tile, with verdicts consistent with the masks.
#include "raster/triangle_trace.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <random>

namespace candela::raster {
namespace {

TEST(TriangleTrace, RecordsTheRealTraversal) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<float> u(-20.0f, 220.0f);
  const PixelRect clip{0, 0, 200, 200};
  int partial_blocks = 0, inside_blocks = 0;
  for (int n = 0; n < 50; ++n) {
    const Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    const TriangleTrace trace = trace_triangle(a, b, c, clip);
    const auto setup = setup_triangle(a, b, c, clip);
    ASSERT_EQ(trace.setup.has_value(), setup.has_value());
    if (!setup) continue;
    int64_t pixels = 0;
    rasterize_triangle_pixels(*setup, [&](int, int) { ++pixels; });
    EXPECT_EQ(trace.covered_pixels, pixels);
    int tiles = 0;
    int64_t masked = 0;
    for (const TraversalStep& step : trace.steps) {
      EXPECT_FALSE(step.region.empty());
      if (step.level == TraversalStep::Level::kTile) {
        ++tiles;
        continue;
      }
      masked += std::popcount(step.covered);
      if (step.result == RegionTest::kOutside) {
        EXPECT_EQ(step.covered, 0u);
      }
      if (step.result == RegionTest::kInside) {
        ++inside_blocks;
        EXPECT_NE(step.covered, 0u);
      }
      if (step.result == RegionTest::kPartial) ++partial_blocks;
    }
    EXPECT_EQ(tiles, tiles_overlapped(*setup).count());
    EXPECT_EQ(masked, pixels);
  }
  EXPECT_GT(partial_blocks, 100);
  EXPECT_GT(inside_blocks, 100);
}

TEST(TriangleTrace, RejectedTriangleHasNoSteps) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const TriangleTrace trace = trace_triangle({nan, 0}, {10, 0}, {0, 10}, {0, 0, 64, 64});
  EXPECT_FALSE(trace.setup);
  EXPECT_TRUE(trace.steps.empty());
  EXPECT_EQ(trace.covered_pixels, 0);
}

}  // namespace
}  // namespace candela::raster
