#include "raster/clip_polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace candela::raster {
namespace {

constexpr ClipWindow kWindow{-1.0f, -2.0f, 3.0f, 1.0f};

// Exact reference for (convex polygon ∩ axis-aligned rectangle) area, written
// without clipping: the overlap length of a vertical line x with the
// intersection is piecewise linear in x, with breaks only at polygon vertices,
// the rectangle's sides and where polygon edges cross y = ymin / ymax, so the
// trapezoid rule between consecutive breaks is exact.
double vertical_overlap(std::span<const Vec2> convex, const ClipWindow& w, double x) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < convex.size(); ++i) {
    Vec2d a(convex[i]), b(convex[(i + 1) % convex.size()]);
    if (a.x > b.x) std::swap(a, b);
    if (x < a.x || x > b.x) continue;
    double y = a.x == b.x ? a.y : a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    double y2 = a.x == b.x ? b.y : y;
    lo = std::min({lo, y, y2});
    hi = std::max({hi, y, y2});
  }
  return std::max(0.0, std::min(hi, double(w.ymax)) - std::max(lo, double(w.ymin)));
}

double reference_area(std::span<const Vec2> convex, const ClipWindow& w) {
  std::vector<double> breaks{w.xmin, w.xmax};
  for (size_t i = 0; i < convex.size(); ++i) {
    Vec2d a(convex[i]), b(convex[(i + 1) % convex.size()]);
    breaks.push_back(a.x);
    for (double y : {double(w.ymin), double(w.ymax)}) {
      if ((a.y - y) * (b.y - y) < 0) breaks.push_back(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y));
    }
  }
  std::sort(breaks.begin(), breaks.end());
  double area = 0;
  for (size_t i = 0; i + 1 < breaks.size(); ++i) {
    double x0 = std::clamp(breaks[i], double(w.xmin), double(w.xmax));
    double x1 = std::clamp(breaks[i + 1], double(w.xmin), double(w.xmax));
    if (x1 <= x0) continue;
    // Evaluate just inside the interval: at a vertical polygon edge the
    // overlap jumps, and the limit from inside is what integrates.
    double e = (x1 - x0) * 1e-9;
    area += 0.5 * (x1 - x0) *
            (vertical_overlap(convex, w, x0 + e) + vertical_overlap(convex, w, x1 - e));
  }
  return area;
}

// A random convex polygon: sorted angles on a random ellipse (CCW), or
// reversed to clockwise, sometimes snapped to integers (collinear / boundary).
std::vector<Vec2> random_convex(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  int n = 3 + static_cast<int>(unit(rng) * 8);
  std::vector<double> angles(n);
  for (double& a : angles) a = unit(rng) * 6.283185307179586;
  std::sort(angles.begin(), angles.end());
  double cx = -3 + 8 * unit(rng), cy = -4 + 7 * unit(rng);
  double rx = 0.2 + 4 * unit(rng), ry = 0.2 + 4 * unit(rng);
  bool snap = unit(rng) < 0.2;
  std::vector<Vec2> p;
  for (double a : angles) {
    Vec2 v{float(cx + rx * std::cos(a)), float(cy + ry * std::sin(a))};
    if (snap) v = {std::round(v.x), std::round(v.y)};
    p.push_back(v);
  }
  if (!is_convex_ccw(p)) return {};  // snapping may have broken it: caller skips
  if (unit(rng) < 0.3) std::reverse(p.begin(), p.end());
  return p;
}

TEST(ClipPolygon, InsideOutsideAndCovering) {
  std::vector<Vec2> inside{{0, 0}, {1, 0}, {0, 0.5f}};
  EXPECT_EQ(clip_polygon_sutherland_hodgman(inside, kWindow), inside);
  std::vector<Vec2> outside{{5, 5}, {6, 5}, {5, 6}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(outside, kWindow).empty());
  std::vector<Vec2> covering{{-10, -10}, {10, -10}, {0, 20}};
  auto r = clip_polygon_sutherland_hodgman(covering, kWindow);
  EXPECT_DOUBLE_EQ(polygon_signed_area(r), 12.0);
  // Surrounding the window diagonally but with no vertex inside.
  std::vector<Vec2> diamond{{1, -6}, {7, -0.5f}, {1, 5}, {-5, -0.5f}};
  EXPECT_NEAR(polygon_signed_area(clip_polygon_sutherland_hodgman(diamond, kWindow)),
              reference_area(diamond, kWindow), 1e-9);
  // Sharing only an edge or a corner with the window: nothing of positive area.
  std::vector<Vec2> edge_neighbour{{3, -2}, {5, -2}, {5, 1}, {3, 1}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(edge_neighbour, kWindow).empty());
  std::vector<Vec2> corner_neighbour{{3, 1}, {4, 1}, {4, 2}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(corner_neighbour, kWindow).empty());
}

TEST(ClipPolygon, DegenerateAndInvalidInput) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Vec2> two{{0, 0}, {1, 1}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(two, kWindow).empty());
  std::vector<Vec2> collinear{{-5, 0}, {0, 0}, {5, 0}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(collinear, kWindow).empty());
  std::vector<Vec2> with_nan{{0, 0}, {nan, 0}, {0, 1}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(with_nan, kWindow).empty());
  std::vector<Vec2> huge{{-1e30f, -1e30f}, {1e30f, -1e30f}, {0, 1e30f}};
  EXPECT_NEAR(polygon_signed_area(clip_polygon_sutherland_hodgman(huge, kWindow)), 12.0, 1e-6);
  std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Vec2> clockwise_window{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(square, clockwise_window).empty());
  std::vector<Vec2> concave_window{{0, 0}, {2, 0}, {1, 0.5f}, {2, 2}, {0, 2}};
  EXPECT_FALSE(is_convex_ccw(concave_window));
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(square, concave_window).empty());
  EXPECT_TRUE(clip_polygon_sutherland_hodgman(square, ClipWindow{0, 0, 0, 1}).empty());
  EXPECT_TRUE(is_convex_ccw(square));
}

TEST(ClipPolygon, ConcavePolygonKeepsExactArea) {
  // A "U" whose two arms stick out of the window's top: clipped it falls apart
  // into two pieces joined by a zero-area bridge; the area is still exact.
  std::vector<Vec2> u{{-0.5f, -1}, {2.5f, -1}, {2.5f, 3}, {2, 3},
                      {2, 0},      {0, 0},     {0, 3},    {-0.5f, 3}};
  auto r = clip_polygon_sutherland_hodgman(u, kWindow);
  EXPECT_NEAR(polygon_signed_area(r), 3 * 1 + 2 * 0.5 * 1, 1e-9);
}

TEST(ClipPolygon, TraceShowsEveryStage) {
  std::vector<Vec2> tri{{-3, 0}, {1, 0}, {1, 4}};
  auto trace = trace_polygon_sutherland_hodgman(tri, window_polygon(kWindow));
  ASSERT_EQ(trace.after_edge.size(), 4u);
  EXPECT_EQ(trace.after_edge[0].size(), 3u);  // bottom edge y = -2: all inside
  EXPECT_EQ(trace.after_edge[1].size(), 3u);  // right edge x = 3: all inside
  EXPECT_EQ(trace.after_edge[2].size(), 4u);  // top y = 1 cuts the apex off
  EXPECT_EQ(trace.after_edge[3].size(), 4u);  // left x = -1 cuts (-3, 0) off
  EXPECT_EQ(trace.result, clip_polygon_sutherland_hodgman(tri, kWindow));
  EXPECT_TRUE(trace_polygon_sutherland_hodgman(tri, std::vector<Vec2>{}).invalid_input);
}

TEST(ClipPolygonProperty, AreaMatchesExactReferenceForRectangles) {
  std::mt19937 rng(1974);
  int tested = 0, empty = 0;
  for (int i = 0; i < 5000; ++i) {
    auto polygon = random_convex(rng);
    if (polygon.empty()) continue;
    ++tested;
    auto clipped = clip_polygon_sutherland_hodgman(polygon, kWindow);
    empty += clipped.empty();
    const double expected = reference_area(polygon, kWindow);
    const double orientation = polygon_signed_area(polygon) > 0 ? 1 : -1;
    ASSERT_NEAR(orientation * polygon_signed_area(clipped), expected, 1e-5) << i;
    for (Vec2 v : clipped) {
      ASSERT_TRUE(v.x >= kWindow.xmin && v.x <= kWindow.xmax && v.y >= kWindow.ymin &&
                  v.y <= kWindow.ymax)
          << i;
    }
  }
  EXPECT_GT(tested, 4000);
  EXPECT_GT(empty, 100);
  EXPECT_LT(empty, tested / 2);
}

TEST(ClipPolygonProperty, ConvexIntersectionIsSymmetric) {
  // For two convex CCW polygons, clip(P, W) and clip(W, P) are the same region.
  std::mt19937 rng(1984);
  int tested = 0;
  for (int i = 0; i < 3000; ++i) {
    auto p = random_convex(rng), w = random_convex(rng);
    if (p.empty() || w.empty() || !is_convex_ccw(p) || !is_convex_ccw(w)) continue;
    ++tested;
    auto pw = clip_polygon_sutherland_hodgman(p, w);
    auto wp = clip_polygon_sutherland_hodgman(w, p);
    ASSERT_NEAR(polygon_signed_area(pw), polygon_signed_area(wp), 1e-5) << i;
    ASSERT_GE(polygon_signed_area(pw), 0) << i;
    for (Vec2 v : pw) {  // every vertex inside every window edge (with rounding)
      for (size_t k = 0; k < w.size(); ++k) {
        Vec2d a(w[k]), b(w[(k + 1) % w.size()]);
        ASSERT_GE(cross(b - a, Vec2d(v) - a), -1e-5 * (1 + length(b - a))) << i;
      }
    }
  }
  EXPECT_GT(tested, 1000);
}

}  // namespace
}  // namespace candela::raster
