#include "raster/bresenham.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "raster/dda.hpp"

namespace candela::raster {
namespace {

__extension__ typedef __int128 Int128;  // exact products of 32-bit differences

struct Segment {
  Vec2i p0, p1;
};

bool x_major(Segment s) {
  return std::llabs(int64_t{s.p1.x} - s.p0.x) >= std::llabs(int64_t{s.p1.y} - s.p0.y);
}

// Twice the signed minor-axis distance from candidate c to the true line at
// major coordinate m, times |d major|: exact, so ties are exact zeros of
// |value| − |d major|.
Int128 scaled_minor_error(Segment s, int64_t m, int64_t c) {
  const bool xm = x_major(s);
  const int64_t m0 = xm ? s.p0.x : s.p0.y, v0 = xm ? s.p0.y : s.p0.x;
  const int64_t dm = (xm ? s.p1.x : s.p1.y) - m0, dv = (xm ? s.p1.y : s.p1.x) - v0;
  if (dm == 0) return 2 * Int128(c - v0);
  const Int128 value = 2 * (Int128(c - v0) * dm - Int128(m - m0) * dv);
  return dm < 0 ? -value : value;
}

Int128 abs128(Int128 v) {
  return v < 0 ? -v : v;
}

// Brute force: in each column (row) of the major axis, the candidate nearest
// the true line along the minor axis, ties to the smaller coordinate.
int64_t nearest_minor(Segment s, int64_t m) {
  const bool xm = x_major(s);
  const double m0 = xm ? s.p0.x : s.p0.y, v0 = xm ? s.p0.y : s.p0.x;
  const double dm = (xm ? s.p1.x : s.p1.y) - m0, dv = (xm ? s.p1.y : s.p1.x) - v0;
  const double estimate = dm == 0 ? v0 : v0 + (double(m) - m0) * dv / dm;
  const auto centre = static_cast<int64_t>(std::floor(estimate));
  int64_t best = centre - 2;
  for (int64_t c = centre - 1; c <= centre + 2; ++c) {
    if (abs128(scaled_minor_error(s, m, c)) < abs128(scaled_minor_error(s, m, best))) best = c;
  }
  return best;
}

std::vector<Vec2i> reference_pixels(Segment s, PixelRect bounds) {
  const bool xm = x_major(s);
  const int64_t m0 = xm ? s.p0.x : s.p0.y, m1 = xm ? s.p1.x : s.p1.y;
  const int64_t step = m1 >= m0 ? 1 : -1;
  const int64_t low = xm ? bounds.x_begin : bounds.y_begin,
                high = xm ? (int64_t{bounds.x_end} - 1) : (int64_t{bounds.y_end} - 1);
  std::vector<Vec2i> pixels;
  for (int64_t m = std::clamp(m0, low, high);; m += step) {
    if ((m - m0) * step >= 0 && (m1 - m) * step >= 0 && m >= low && m <= high) {
      const int64_t c = nearest_minor(s, m);
      const Vec2i p = xm ? Vec2i(int32_t(m), int32_t(c)) : Vec2i(int32_t(c), int32_t(m));
      if (bounds.contains(p.x, p.y)) pixels.push_back(p);
    }
    if (m == std::clamp(m1, low, high)) break;
  }
  return pixels;
}

constexpr PixelRect kEverything{
    std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::min(),
    std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::max()};

std::vector<Segment> random_segments(int count, int range, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int32_t> coord(-range, range);
  std::vector<Segment> segments;
  for (int i = 0; i < count; ++i)
    segments.push_back({{coord(rng), coord(rng)}, {coord(rng), coord(rng)}});
  return segments;
}

// Random segments plus every special case: the eight octants, axis-aligned,
// diagonal, single points, exact ties, long lines.
std::vector<Segment> test_segments() {
  std::vector<Segment> segments = random_segments(3000, 40, 1965);
  const auto wide = random_segments(300, 3000, 1991);
  segments.insert(segments.end(), wide.begin(), wide.end());
  const Vec2i o{3, -2};
  for (Vec2i d :
       {Vec2i{7, 3},  Vec2i{3, 7},  Vec2i{-3, 7}, Vec2i{-7, 3},  Vec2i{-7, -3}, Vec2i{-3, -7},
        Vec2i{3, -7}, Vec2i{7, -3}, Vec2i{9, 0},  Vec2i{-9, 0},  Vec2i{0, 9},   Vec2i{0, -9},
        Vec2i{5, 5},  Vec2i{-5, 5}, Vec2i{5, -5}, Vec2i{-5, -5}, Vec2i{0, 0},   Vec2i{4, 2},
        Vec2i{-4, 2}, Vec2i{2, -4}, Vec2i{10, 1}, Vec2i{-10, -3}}) {
    segments.push_back({o, o + d});
  }
  segments.push_back({{-30000, 7}, {29999, -12345}});
  segments.push_back({{5, -40000}, {-1234, 39999}});
  return segments;
}

TEST(Bresenham, KnownPixelsInFirstOctant) {
  const std::vector<Vec2i> expected{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(line_pixels_bresenham({0, 0}, {5, 2}), expected);
}

TEST(Bresenham, ExactTiesGoToTheSmallerMinorCoordinateInBothDirections) {
  // y = x/2 passes exactly half-way between two rows at x = 1 and x = 3.
  const std::vector<Vec2i> forward{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}};
  EXPECT_EQ(line_pixels_bresenham({0, 0}, {4, 2}), forward);
  const std::vector<Vec2i> backward(forward.rbegin(), forward.rend());
  EXPECT_EQ(line_pixels_bresenham({4, 2}, {0, 0}), backward);
}

TEST(Bresenham, SinglePointIsOnePixel) {
  const std::vector<Vec2i> expected{{-7, 12}};
  EXPECT_EQ(line_pixels_bresenham({-7, 12}, {-7, 12}), expected);
}

TEST(Bresenham, EqualsExactNearestPixelReference) {
  for (const Segment& s : test_segments()) {
    ASSERT_EQ(line_pixels_bresenham(s.p0, s.p1), reference_pixels(s, kEverything))
        << s.p0.x << "," << s.p0.y << " -> " << s.p1.x << "," << s.p1.y;
  }
}

TEST(Bresenham, CountEndpointsConnectivityAndDistance) {
  for (const Segment& s : test_segments()) {
    const std::vector<Vec2i> pixels = line_pixels_bresenham(s.p0, s.p1);
    const int64_t dx = std::llabs(int64_t{s.p1.x} - s.p0.x);
    const int64_t dy = std::llabs(int64_t{s.p1.y} - s.p0.y);
    ASSERT_EQ(int64_t(pixels.size()), std::max(dx, dy) + 1);
    EXPECT_EQ(pixels.front(), s.p0);
    EXPECT_EQ(pixels.back(), s.p1);
    const bool xm = x_major(s);
    for (size_t i = 0; i < pixels.size(); ++i) {
      const Vec2i p = pixels[i];
      // Within half a pixel of the true line along the minor axis.
      const Int128 error = scaled_minor_error(s, xm ? p.x : p.y, xm ? p.y : p.x);
      ASSERT_LE(abs128(error), Int128(std::max(dx, dy))) << "pixel " << i;
      if (i == 0) continue;
      // 8-connected, one step along the major axis each time.
      const int64_t step_x = std::llabs(int64_t{p.x} - pixels[i - 1].x);
      const int64_t step_y = std::llabs(int64_t{p.y} - pixels[i - 1].y);
      ASSERT_EQ(xm ? step_x : step_y, 1);
      ASSERT_LE(xm ? step_y : step_x, 1);
    }
  }
}

TEST(Bresenham, SamePixelsInBothDirections) {
  for (const Segment& s : test_segments()) {
    std::vector<Vec2i> forward = line_pixels_bresenham(s.p0, s.p1);
    std::vector<Vec2i> backward = line_pixels_bresenham(s.p1, s.p0);
    std::reverse(backward.begin(), backward.end());
    ASSERT_EQ(forward, backward);
  }
}

// Where the DDA and Bresenham disagree, the true line must pass exactly
// half-way between the two pixels (or within the DDA's accumulated rounding,
// which for these lengths is far below one part in 2·|d major|).
TEST(Bresenham, EqualsDdaExceptAtExactTies) {
  int disagreements = 0;
  for (const Segment& s : test_segments()) {
    const std::vector<Vec2i> bresenham = line_pixels_bresenham(s.p0, s.p1);
    const std::vector<Vec2i> dda = line_pixels_dda(s.p0, s.p1);
    ASSERT_EQ(bresenham.size(), dda.size());
    const bool xm = x_major(s);
    const int64_t dm =
        std::max(std::llabs(int64_t{s.p1.x} - s.p0.x), std::llabs(int64_t{s.p1.y} - s.p0.y));
    for (size_t i = 0; i < dda.size(); ++i) {
      if (bresenham[i] == dda[i]) continue;
      ++disagreements;
      const Vec2i b = bresenham[i], d = dda[i];
      ASSERT_EQ(xm ? b.x : b.y, xm ? d.x : d.y);
      EXPECT_EQ(abs128(scaled_minor_error(s, xm ? b.x : b.y, xm ? b.y : b.x)), Int128(dm));
      EXPECT_EQ(abs128(scaled_minor_error(s, xm ? d.x : d.y, xm ? d.y : d.x)), Int128(dm));
    }
  }
  EXPECT_GT(disagreements, 0) << "the test set should contain exact ties";
}

TEST(Bresenham, ClippedEqualsUnclippedFilteredByBounds) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int32_t> corner(-50, 50), extent(-3, 30);
  for (const Segment& s : random_segments(2000, 60, 11)) {
    const int32_t x = corner(rng), y = corner(rng);
    const PixelRect bounds{x, y, x + extent(rng) + 1, y + extent(rng) + 1};
    std::vector<Vec2i> expected;
    for (Vec2i p : line_pixels_bresenham(s.p0, s.p1)) {
      if (bounds.contains(p.x, p.y)) expected.push_back(p);
    }
    ASSERT_EQ(line_pixels_bresenham(s.p0, s.p1, bounds), expected);
  }
}

TEST(Bresenham, HugeEndpointsClippedToAViewportMatchTheReference) {
  constexpr int32_t kMin = std::numeric_limits<int32_t>::min();
  constexpr int32_t kMax = std::numeric_limits<int32_t>::max();
  const PixelRect viewport = pixel_rect_of_size(64, 48);
  const std::vector<Segment> segments{{{kMin, kMin}, {kMax, kMax}},
                                      {{kMin, kMax}, {kMax, kMin + 3}},
                                      {{kMax, 20}, {kMin, 30}},
                                      {{-5, kMin}, {40, kMax}},
                                      {{kMin, -1000000000}, {kMax, 1000000000}},
                                      {{kMax, kMax}, {kMax - 1, kMin}},
                                      {{kMin, 0}, {kMax, 1}},
                                      {{10, 10}, {kMax, kMax - 7}}};
  for (const Segment& s : segments) {
    int visited = 0;
    draw_line_bresenham(s.p0, s.p1, viewport, [&](int32_t x, int32_t y) {
      EXPECT_TRUE(viewport.contains(x, y));
      ++visited;
    });
    EXPECT_LE(visited, 64);
    EXPECT_EQ(line_pixels_bresenham(s.p0, s.p1, viewport), reference_pixels(s, viewport))
        << s.p0.x << "," << s.p0.y << " -> " << s.p1.x << "," << s.p1.y;
  }
  // The diagonal through the whole int32 plane crosses the viewport.
  EXPECT_EQ(line_pixels_bresenham({kMin, kMin}, {kMax, kMax}, viewport).size(), 48u);
}

TEST(Bresenham, EmptyOrOffscreenBoundsDrawNothing) {
  EXPECT_TRUE(line_pixels_bresenham({0, 0}, {10, 3}, PixelRect{}).empty());
  EXPECT_TRUE(line_pixels_bresenham({0, 0}, {10, 3}, PixelRect{20, 0, 31, 11}).empty());
  EXPECT_TRUE(line_pixels_bresenham({0, 0}, {10, 3}, PixelRect{0, 5, 11, 11}).empty());
}

TEST(BresenhamTrace, RecordsTheSameWalkWithItsDecisionVariable) {
  for (const Segment& s : random_segments(500, 30, 3)) {
    const BresenhamTrace trace = trace_line_bresenham(s.p0, s.p1);
    const std::vector<Vec2i> pixels = line_pixels_bresenham(s.p0, s.p1);
    ASSERT_FALSE(trace.truncated);
    ASSERT_EQ(trace.steps.size(), pixels.size());
    int64_t decision = trace.initial_decision;
    EXPECT_EQ(decision, 2 * trace.minor_delta - trace.major_delta);
    for (size_t i = 0; i < pixels.size(); ++i) {
      const BresenhamTraceStep& step = trace.steps[i];
      ASSERT_EQ(step.pixel, pixels[i]);
      ASSERT_EQ(step.decision, decision);
      const bool last = i + 1 == pixels.size();
      const bool moved = !last && (trace.x_major ? pixels[i + 1].y != step.pixel.y
                                                 : pixels[i + 1].x != step.pixel.x);
      ASSERT_EQ(step.minor_stepped, moved);
      ASSERT_EQ(step.minor_stepped, !last && decision > trace.tie_threshold);
      if (step.minor_stepped) decision -= 2 * trace.major_delta;
      decision += 2 * trace.minor_delta;
    }
  }
}

TEST(BresenhamTrace, HugeLineIsTruncatedNotWalked) {
  constexpr int32_t kMax = std::numeric_limits<int32_t>::max();
  const BresenhamTrace trace = trace_line_bresenham({-kMax, 0}, {kMax, 3}, 100);
  EXPECT_TRUE(trace.truncated);
  ASSERT_EQ(trace.steps.size(), 100u);
  EXPECT_EQ(trace.steps.front().pixel, Vec2i(-kMax, 0));
  EXPECT_EQ(trace.major_delta, 2 * int64_t{kMax});
}

}  // namespace
}  // namespace candela::raster
