#include "raster/wu_line.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

constexpr PixelRect kCanvas{-20, -20, 121, 121};

struct Segment {
  Vec2 p0, p1;
};

std::vector<Segment> random_segments(int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(0.0f, 100.0f);
  std::vector<Segment> segments;
  for (int i = 0; i < count; ++i)
    segments.push_back({{coord(rng), coord(rng)}, {coord(rng), coord(rng)}});
  // Axis-aligned, diagonal, steep, integer and half-integer endpoints.
  segments.push_back({{10.5f, 20.5f}, {60.5f, 20.5f}});
  segments.push_back({{10.5f, 20.5f}, {10.5f, 90.25f}});
  segments.push_back({{5.0f, 5.0f}, {50.0f, 50.0f}});
  segments.push_back({{50.0f, 5.0f}, {5.0f, 50.0f}});
  segments.push_back({{30.2f, 1.0f}, {31.7f, 99.0f}});
  segments.push_back({{12.0f, 3.0f}, {13.0f, 3.4f}});
  return segments;
}

bool x_major(Segment s) {
  return std::fabs(s.p1.x - s.p0.x) >= std::fabs(s.p1.y - s.p0.y);
}

// Samples grouped by their major-axis pixel index.
std::map<int32_t, std::vector<WuSample>> by_column(const std::vector<WuSample>& samples,
                                                   bool major_is_x) {
  std::map<int32_t, std::vector<WuSample>> columns;
  for (const WuSample& s : samples) columns[major_is_x ? s.x : s.y].push_back(s);
  return columns;
}

TEST(WuLine, InteriorColumnsSumToOneAndCentroidLiesOnTheLine) {
  for (const Segment& seg : random_segments(2000, 1991)) {
    const bool xm = x_major(seg);
    const double m0 = xm ? seg.p0.x : seg.p0.y, m1 = xm ? seg.p1.x : seg.p1.y;
    const double v0 = xm ? seg.p0.y : seg.p0.x, v1 = xm ? seg.p1.y : seg.p1.x;
    const double low = std::min(m0, m1), high = std::max(m0, m1);
    int interior = 0;
    for (const auto& [column, samples] : by_column(line_samples_wu(seg.p0, seg.p1, kCanvas), xm)) {
      ASSERT_LE(samples.size(), 2u);
      double sum = 0, weighted = 0;
      for (const WuSample& s : samples) {
        ASSERT_GT(s.coverage, 0.0f);
        ASSERT_LE(s.coverage, 1.0f);
        sum += s.coverage;
        weighted += s.coverage * ((xm ? s.y : s.x) + 0.5);
      }
      // The segment's extent inside this column (window coordinates).
      const double extent = std::min(high, column + 1.0) - std::max(low, double(column));
      ASSERT_NEAR(sum, extent, 1e-5);
      if (column < low || column + 1.0 > high) continue;
      ++interior;
      ASSERT_NEAR(sum, 1.0, 1e-5);
      const double centre = column + 0.5;
      const double true_minor = v0 + (centre - m0) * (v1 - v0) / (m1 - m0);
      ASSERT_NEAR(weighted / sum, true_minor, 1e-4);
    }
    EXPECT_GE(interior, int(std::floor(high - low)) - 1);
  }
}

TEST(WuLine, TotalCoverageIsTheMajorAxisLength) {
  for (const Segment& seg : random_segments(500, 5)) {
    double total = 0;
    for (const WuSample& s : line_samples_wu(seg.p0, seg.p1, kCanvas)) total += s.coverage;
    const double length = std::max(std::fabs(seg.p1.x - seg.p0.x), std::fabs(seg.p1.y - seg.p0.y));
    ASSERT_NEAR(total, length, 1e-3);
  }
}

TEST(WuLine, EndpointColumnsGetTheCoveredFraction) {
  // From x = 2.25 to 7.75 at y = 4.5 (row 4's centre): column 2 holds 0.75
  // of a pixel, column 7 also 0.75, columns 3..6 one each.
  const std::vector<WuSample> expected{{2, 4, 0.75f}, {3, 4, 1.0f}, {4, 4, 1.0f},
                                       {5, 4, 1.0f},  {6, 4, 1.0f}, {7, 4, 0.75f}};
  EXPECT_EQ(line_samples_wu({2.25f, 4.5f}, {7.75f, 4.5f}, kCanvas), expected);
  // Both ends in one column: the coverage is the length.
  const std::vector<WuSample> short_line{{3, 4, 0.5f}};
  EXPECT_EQ(line_samples_wu({3.25f, 4.5f}, {3.75f, 4.5f}, kCanvas), short_line);
}

TEST(WuLine, SplitsBetweenTwoRowsByDistance) {
  // y = 5.25 lies 0.75 above row 4's centre (4.5) and 0.25 below row 5's
  // (5.5): row 5 gets three quarters of each column's weight (0.5 here).
  const std::vector<WuSample> samples = line_samples_wu({10.5f, 5.25f}, {11.5f, 5.25f}, kCanvas);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(samples[0].y, 4);
  EXPECT_NEAR(samples[0].coverage, 0.5f * 0.25f, 1e-6);
  EXPECT_EQ(samples[1].y, 5);
  EXPECT_NEAR(samples[1].coverage, 0.5f * 0.75f, 1e-6);
}

TEST(WuLine, SameSamplesInBothDirectionsAndUnderTransposition) {
  for (const Segment& seg : random_segments(500, 9)) {
    EXPECT_EQ(line_samples_wu(seg.p0, seg.p1, kCanvas), line_samples_wu(seg.p1, seg.p0, kCanvas));
    if (std::fabs(seg.p1.x - seg.p0.x) == std::fabs(seg.p1.y - seg.p0.y)) continue;
    std::vector<WuSample> transposed =
        line_samples_wu({seg.p0.y, seg.p0.x}, {seg.p1.y, seg.p1.x}, kCanvas);
    for (WuSample& s : transposed) std::swap(s.x, s.y);
    EXPECT_EQ(line_samples_wu(seg.p0, seg.p1, kCanvas), transposed);
  }
}

TEST(WuLine, BoundsKeepExactlyTheSamplesInside) {
  const PixelRect viewport{20, 30, 60, 70};
  for (const Segment& seg : random_segments(500, 13)) {
    std::vector<WuSample> expected;
    for (const WuSample& s : line_samples_wu(seg.p0, seg.p1, kCanvas)) {
      if (viewport.contains(s.x, s.y)) expected.push_back(s);
    }
    ASSERT_EQ(line_samples_wu(seg.p0, seg.p1, viewport), expected);
  }
}

TEST(WuLine, DegenerateAndNonFiniteInputDrawsNothing) {
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(line_samples_wu({3.0f, 4.0f}, {3.0f, 4.0f}, kCanvas).empty());
  EXPECT_TRUE(line_samples_wu({kNan, 4.0f}, {30.0f, 4.0f}, kCanvas).empty());
  EXPECT_TRUE(line_samples_wu({0.0f, 4.0f}, {kInf, 4.0f}, kCanvas).empty());
  EXPECT_TRUE(line_samples_wu({-kInf, kInf}, {0.0f, kNan}, kCanvas).empty());
  EXPECT_TRUE(line_samples_wu({0.0f, 4.0f}, {30.0f, 4.0f}, PixelRect{}).empty());
}

TEST(WuLine, HugeEndpointsStayInsideTheBoundsAndFinish) {
  const PixelRect viewport = pixel_rect_of_size(64, 48);
  const std::vector<Segment> segments{{{-1e30f, -1e30f}, {1e30f, 1e30f}},
                                      {{-1e30f, 10.0f}, {1e30f, 30.0f}},
                                      {{20.0f, -3e38f}, {25.0f, 3e38f}},
                                      {{-3e38f, 3e38f}, {3e38f, -3e38f}},
                                      {{1e30f, 1e30f}, {2e30f, 2e30f}}};
  for (const Segment& seg : segments) {
    const std::vector<WuSample> samples = line_samples_wu(seg.p0, seg.p1, viewport);
    EXPECT_LE(samples.size(), 2u * 64u);
    for (const WuSample& s : samples) {
      EXPECT_TRUE(viewport.contains(s.x, s.y));
      EXPECT_GT(s.coverage, 0.0f);
      EXPECT_LE(s.coverage, 1.0f);
    }
  }
  // A horizontal line through the whole plane still draws its row.
  EXPECT_EQ(line_samples_wu({-1e30f, 10.5f}, {1e30f, 10.5f}, viewport).size(), 64u);
}

}  // namespace
}  // namespace candela::raster
