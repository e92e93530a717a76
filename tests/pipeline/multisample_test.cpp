// Multisampling (pipeline/multisample.hpp): sample patterns, the resolve's
// rounding, coverage per sample (the resolved intensity of a shape is its
// area), GL_MULTISAMPLE off (the single-sample image), depth per sample,
// sample coverage masks, alpha to coverage, clears and robustness.
#include "pipeline/multisample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

// A framebuffer with `samples` samples, cleared to black.
struct MultisampleTarget {
  TestTarget target;
  SampleBuffers samples;
  MultisampleTarget(int width, int height, int sample_count, int depth_bits = 0)
      : target(width, height, depth_bits) {
    samples.resize(target.framebuffer, sample_count);
    target.framebuffer.samples = &samples;
  }
  Framebuffer& framebuffer() { return target.framebuffer; }
  // Sum of the red channel over the image, in 0..255 units.
  double red_sum() const {
    double sum = 0;
    for (int y = 0; y < target.framebuffer.height(); ++y)
      for (int x = 0; x < target.framebuffer.width(); ++x) sum += target.red(x, y);
    return sum;
  }
};

void draw(Pipeline& pipeline, const DrawState& state, Primitive primitive,
          const std::vector<VertexInput>& vertices, Framebuffer& framebuffer) {
  pipeline.draw(state, primitive, vertices, framebuffer);
  pipeline.finish();
}

TEST(Multisample, PatternsAreLlvmpipesAndTheD3DOnes) {
  const std::span<const Vec2> four = sample_positions(4);
  ASSERT_EQ(four.size(), 4u);
  // glGetMultisamplefv(GL_SAMPLE_POSITION) under Mesa 22.3 llvmpipe.
  EXPECT_EQ(four[0], (Vec2{0.375f, 0.125f}));
  EXPECT_EQ(four[1], (Vec2{0.875f, 0.375f}));
  EXPECT_EQ(four[2], (Vec2{0.125f, 0.625f}));
  EXPECT_EQ(four[3], (Vec2{0.625f, 0.875f}));
  for (int n : {4, 8}) {
    const std::span<const Vec2> p = sample_positions(n);
    ASSERT_EQ(p.size(), static_cast<size_t>(n));
    Vec2 sum{0, 0};
    std::set<float> columns, rows;
    for (Vec2 s : p) {
      EXPECT_GT(s.x, 0.0f);
      EXPECT_LT(s.x, 1.0f);
      EXPECT_GT(s.y, 0.0f);
      EXPECT_LT(s.y, 1.0f);
      EXPECT_EQ(s.x * 16.0f, std::floor(s.x * 16.0f)) << "a multiple of 1/16 pixel";
      sum = sum + s;
      columns.insert(s.x), rows.insert(s.y);
    }
    // Centred on the pixel centre, and every sample in its own row and column
    // (the patterns resolve any edge's slope).
    EXPECT_FLOAT_EQ(sum.x / static_cast<float>(n), 0.5f);
    EXPECT_FLOAT_EQ(sum.y / static_cast<float>(n), 0.5f);
    EXPECT_EQ(columns.size(), static_cast<size_t>(n));
    EXPECT_EQ(rows.size(), static_cast<size_t>(n));
  }
  EXPECT_TRUE(sample_positions(2).empty());
  EXPECT_TRUE(sample_positions(16).empty());
}

TEST(Multisample, ResolveRoundsTheAverageToNearestAsMesa) {
  // Mesa's resolve blit (OSMesa probe): 1, 2, 3 of 4 samples at 255 give
  // 64, 128, 191; (128, 128, 255, 255) gives 192 and (230, 230, 255, 255) 243.
  TestTarget target(1, 1);
  SampleBuffers samples;
  samples.resize(target.framebuffer, 4);
  auto resolve_of = [&](std::array<int, 4> values) {
    for (int s = 0; s < 4; ++s) {
      auto* pixel = static_cast<unsigned char*>(samples.color(s).pixels);
      pixel[0] = static_cast<unsigned char>(values[static_cast<size_t>(s)]);
    }
    resolve_samples(samples, target.framebuffer.color, {0, 0, 1, 1});
    return static_cast<int>(target.memory[0]);
  };
  EXPECT_EQ(resolve_of({255, 0, 0, 0}), 64);
  EXPECT_EQ(resolve_of({255, 255, 0, 0}), 128);
  EXPECT_EQ(resolve_of({255, 255, 255, 0}), 191);
  EXPECT_EQ(resolve_of({128, 128, 255, 255}), 192);
  EXPECT_EQ(resolve_of({230, 230, 255, 255}), 243);
  EXPECT_EQ(resolve_of({7, 7, 7, 7}), 7);
}

TEST(Multisample, ResolvedIntensityIsTheCoveredArea) {
  // Random white triangles, one at a time on black: the resolved intensity
  // summed over the image estimates the area; with 8 samples per pixel the
  // estimate is within a few percent of the exact area for triangles of
  // hundreds of pixels, while pixel-centre sampling alone is exact only on
  // average.
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(2.0f, 62.0f);
  Pipeline pipeline(1);
  for (int n : {4, 8}) {
    for (int trial = 0; trial < 20; ++trial) {
      MultisampleTarget target(64, 64, n);
      const Vec2 a{coordinate(random), coordinate(random)},
          b{coordinate(random), coordinate(random)}, c{coordinate(random), coordinate(random)};
      const double area = std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y)) / 2.0;
      if (area < 200.0) continue;
      draw(pipeline, window_state(64, 64), Primitive::kTriangles,
           {vertex(a.x, a.y), vertex(b.x, b.y), vertex(c.x, c.y)}, target.framebuffer());
      const double perimeter = std::hypot(b.x - a.x, b.y - a.y) + std::hypot(c.x - b.x, c.y - b.y) +
                               std::hypot(a.x - c.x, a.y - c.y);
      // Each edge pixel is off by at most half a sample's worth on average;
      // bound the error by the perimeter's pixels times one sample.
      EXPECT_NEAR(target.red_sum() / 255.0, area, perimeter / n + 1.0)
          << n << " samples, trial " << trial;
    }
  }
}

TEST(Multisample, EdgePixelsTakeIntermediateValues) {
  // A vertical edge at x = 10.5 splits pixel 10's samples: 4× gives 2 of 4
  // (x 0.375 and 0.125 are left of 0.5), so 128.
  Pipeline pipeline(1);
  MultisampleTarget target(16, 4, 4);
  draw(pipeline, window_state(16, 4), Primitive::kQuads,
       {vertex(0, 0), vertex(10.5f, 0), vertex(10.5f, 4), vertex(0, 4)}, target.framebuffer());
  EXPECT_EQ(target.target.red(9, 1), 255);
  EXPECT_EQ(target.target.red(10, 1), 128);
  EXPECT_EQ(target.target.red(11, 1), 0);
}

TEST(Multisample, SliversBetweenPixelCentresStillCoverSamples) {
  // y from 2.55 to 2.9: no pixel centre (2.5, 3.5) inside, but row 2's
  // samples at y 2.625 and 2.875 are.
  Pipeline pipeline(1);
  MultisampleTarget target(16, 6, 4);
  draw(pipeline, window_state(16, 6), Primitive::kQuads,
       {vertex(1, 2.55f), vertex(15, 2.55f), vertex(15, 2.9f), vertex(1, 2.9f)},
       target.framebuffer());
  EXPECT_EQ(target.target.red(8, 2), 128);
  TestTarget single(16, 6);
  draw(pipeline, window_state(16, 6), Primitive::kQuads,
       {vertex(1, 2.55f), vertex(15, 2.55f), vertex(15, 2.9f), vertex(1, 2.9f)},
       single.framebuffer);
  EXPECT_FALSE(single.lit(8, 2));
}

TEST(Multisample, DisabledMultisampleGivesTheSingleSampleImage) {
  std::mt19937 random(3);
  std::uniform_real_distribution<float> coordinate(-4.0f, 36.0f);
  std::vector<VertexInput> vertices;
  for (int i = 0; i < 30; ++i)
    vertices.push_back(vertex(coordinate(random), coordinate(random), 0.0f,
                              {static_cast<float>(i % 3) / 2.0f, 1.0f, 0.5f, 1.0f}));
  DrawState state = window_state(32, 32);
  state.multisample.enabled = false;
  Pipeline pipeline(1);
  MultisampleTarget multi(32, 32, 4);
  TestTarget single(32, 32);
  draw(pipeline, state, Primitive::kTriangles, vertices, multi.framebuffer());
  draw(pipeline, state, Primitive::kTriangles, vertices, single.framebuffer);
  EXPECT_EQ(multi.target.memory, single.memory);
}

TEST(Multisample, DepthIsTestedPerSample) {
  // Two planes crossing along x = 8.5 + 1/8: left of it the red one is in
  // front, right of it the green one. The pixel the line crosses mixes them.
  Pipeline pipeline(1);
  MultisampleTarget target(16, 2, 4, 24);
  DrawState state = window_state(16, 2);
  state.depth_test_enabled = true;
  const float cross = 8.625f;
  auto quad = [&](float z_left, float z_right, Vec4 color) {
    // Depth is linear in x: z(x) = z_left + (z_right − z_left)·x / 16.
    draw(pipeline, state, Primitive::kQuads,
         {vertex(0, 0, z_left, color), vertex(16, 0, z_right, color), vertex(16, 2, z_right, color),
          vertex(0, 2, z_left, color)},
         target.framebuffer());
  };
  const float slope = 1.0f / 16.0f;
  quad(-cross * slope, (16 - cross) * slope, {1, 0, 0, 1});  // red: z < 0 left of the crossing
  quad(cross * slope, -(16 - cross) * slope, {0, 1, 0, 1});
  EXPECT_EQ(target.target.red(7, 0), 255);
  EXPECT_EQ(target.target.red(10, 0), 0);
  const int mixed = target.target.red(8, 0);
  EXPECT_GT(mixed, 0);
  EXPECT_LT(mixed, 255);
}

TEST(Multisample, SampleCoverageMaskAsMesa) {
  EXPECT_EQ(sample_coverage_mask(1.0f, false, 4), 0xFu);
  EXPECT_EQ(sample_coverage_mask(0.5f, false, 4), 0x3u);
  EXPECT_EQ(sample_coverage_mask(0.5f, true, 4), 0xCu);
  EXPECT_EQ(sample_coverage_mask(0.74f, false, 4), 0x3u);  // floor(2.96)
  EXPECT_EQ(sample_coverage_mask(0.0f, true, 8), 0xFFu);
  EXPECT_EQ(sample_coverage_mask(std::nanf(""), false, 8), 0u);
  EXPECT_EQ(sample_coverage_mask(7.0f, false, 8), 0xFFu);
  // Drawn: half the samples of every pixel, so a white quad resolves to 128.
  Pipeline pipeline(1);
  MultisampleTarget target(8, 8, 4);
  DrawState state = window_state(8, 8);
  state.multisample.sample_coverage = true;
  state.multisample.coverage_value = 0.5f;
  draw(pipeline, state, Primitive::kQuads, {vertex(0, 0), vertex(8, 0), vertex(8, 8), vertex(0, 8)},
       target.framebuffer());
  EXPECT_EQ(target.target.red(3, 3), 128);
}

TEST(Multisample, AlphaToCoverageGrowsWithAlpha) {
  for (int n : {4, 8}) {
    int previous = 0;
    for (int step = 0; step <= 64; ++step) {
      const float alpha = static_cast<float>(step) / 64.0f;
      int covered = 0;
      for (int s = 0; s < n; ++s) covered += alpha_covers_sample(alpha, s, n);
      EXPECT_GE(covered, previous);
      EXPECT_EQ(covered, static_cast<int>(std::ceil(alpha * static_cast<float>(n))));
      previous = covered;
    }
    EXPECT_FALSE(alpha_covers_sample(0.0f, 0, n));
    EXPECT_TRUE(alpha_covers_sample(1.0f, n - 1, n));
    EXPECT_FALSE(alpha_covers_sample(std::nanf(""), 0, n));
  }
  // Drawn with alpha 0.5 and alpha to one: 2 of 4 samples, each opaque white.
  Pipeline pipeline(1);
  MultisampleTarget target(8, 8, 4);
  DrawState state = window_state(8, 8);
  state.multisample.alpha_to_coverage = true;
  state.multisample.alpha_to_one = true;
  const Vec4 half{1, 1, 1, 0.5f};
  draw(pipeline, state, Primitive::kQuads,
       {vertex(0, 0, 0, half), vertex(8, 0, 0, half), vertex(8, 8, 0, half), vertex(0, 8, 0, half)},
       target.framebuffer());
  EXPECT_EQ(target.target.red(3, 3), 128);
  EXPECT_EQ(static_cast<int>(target.target.color(3, 3).w * 255.0f + 0.5f), 128);
}

TEST(Multisample, ClearReachesEverySample) {
  Pipeline pipeline(1);
  MultisampleTarget target(8, 8, 8);
  draw(pipeline, window_state(8, 8), Primitive::kTriangles,
       {vertex(0, 0), vertex(8, 0), vertex(0, 8)}, target.framebuffer());
  ClearRequest clear;
  clear.color = true;
  clear.color_value = {0.2f, 0.4f, 0.6f, 1.0f};
  clear.rect = target.framebuffer().bounds();
  pipeline.clear(clear, target.framebuffer());
  // A draw that touches nothing new resolves its tiles again: they must
  // still show the clear colour, not the samples from before it.
  draw(pipeline, window_state(8, 8), Primitive::kPoints, {vertex(7.5f, 7.5f, 0, {0, 0, 0, 0})},
       target.framebuffer());
  EXPECT_EQ(target.target.red(2, 2), 51);
  EXPECT_EQ(target.target.red(6, 1), 51);
}

TEST(Multisample, PointsAreSquaresAndLinesRectanglesAtTheSamples) {
  // A point of size 2 at (4, 4): the square [3, 5]², so exactly four pixels,
  // fully covered; a line of width 1 along y = 2 from x = 1 to 7: row 1's
  // and row 2's samples split at y = 2 ± 0.5, so pixels of row 1 and 2 get
  // the samples in [1.5, 2.5].
  Pipeline pipeline(1);
  MultisampleTarget target(8, 8, 4);
  DrawState state = window_state(8, 8);
  state.point_size = 2.0f;
  draw(pipeline, state, Primitive::kPoints, {vertex(4, 4)}, target.framebuffer());
  EXPECT_EQ(target.target.red(3, 3), 255);
  EXPECT_EQ(target.target.red(4, 4), 255);
  EXPECT_EQ(target.target.red(2, 4), 0);
  EXPECT_EQ(target.target.red(5, 4), 0);
  MultisampleTarget lines(8, 8, 4);
  draw(pipeline, state, Primitive::kLines, {vertex(1, 2), vertex(7, 2)}, lines.framebuffer());
  // Samples of row 1 at y 1.625 and 1.875, of row 2 at 2.125 and 2.375.
  EXPECT_EQ(lines.target.red(4, 1), 128);
  EXPECT_EQ(lines.target.red(4, 2), 128);
  EXPECT_EQ(lines.target.red(4, 3), 0);
}

TEST(Multisample, BadInputDrawsNothingWrong) {
  Pipeline pipeline(1);
  MultisampleTarget target(16, 16, 8, 24);
  const float nan = std::nanf(""), inf = INFINITY;
  draw(pipeline, window_state(16, 16), Primitive::kTriangles,
       {vertex(nan, 0), vertex(8, 8), vertex(0, 8), vertex(1e30f, 1e30f), vertex(-1e30f, 4),
        vertex(4, inf), vertex(2, 2), vertex(2, 2), vertex(2, 2)},
       target.framebuffer());
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_TRUE(std::isfinite(target.target.color(x, y).x));
  // Unsupported counts leave the framebuffer single-sampled.
  SampleBuffers none;
  none.resize(target.framebuffer(), 3);
  EXPECT_FALSE(none.active());
}

}  // namespace
}  // namespace candela::pipeline
