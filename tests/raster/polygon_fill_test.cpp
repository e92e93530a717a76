#include "raster/polygon_fill.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

// Brute-force reference at one point, written independently of the scanner:
// an edge counts when y_lo <= y < y_hi and the point lies right of or on it
// (orientation test), which is the documented tie rule.
struct ReferenceResult {
  int crossings = 0;
  int winding = 0;
  double nearest_edge_distance = std::numeric_limits<double>::infinity();
};

ReferenceResult reference_at(const std::vector<Contour>& contours, double px, double py) {
  ReferenceResult result;
  for (const Contour& contour : contours) {
    for (size_t i = 0; i < contour.size(); ++i) {
      const Vec2 a = contour[i];
      const Vec2 b = contour[(i + 1) % contour.size()];
      const double ax = a.x, ay = a.y, bx = b.x, by = b.y;
      const double ex = bx - ax, ey = by - ay;
      const double length = std::hypot(ex, ey);
      if (length > 0) {
        // Distance from the point to the segment, for excluding near ties.
        double t = ((px - ax) * ex + (py - ay) * ey) / (length * length);
        t = std::clamp(t, 0.0, 1.0);
        const double distance = std::hypot(px - (ax + t * ex), py - (ay + t * ey));
        result.nearest_edge_distance = std::min(result.nearest_edge_distance, distance);
      }
      if (ay == by) continue;
      const bool downward = ay > by;
      const double lx = downward ? bx : ax, ly = downward ? by : ay;
      const double hx = downward ? ax : bx, hy = downward ? ay : by;
      if (!(ly <= py && py < hy)) continue;
      const double orientation = (hx - lx) * (py - ly) - (hy - ly) * (px - lx);
      if (orientation <= 0) {  // point right of or on the upward-directed edge
        ++result.crossings;
        result.winding += downward ? 1 : -1;
      }
    }
  }
  return result;
}

bool reference_inside(const ReferenceResult& r, FillRule rule) {
  return rule == FillRule::kEvenOdd ? (r.crossings % 2 == 1) : r.winding != 0;
}

// Coverage count per pixel of rect, checking every span lies inside it.
std::vector<int> coverage(const std::vector<Contour>& contours, FillRule rule, PixelRect rect) {
  const int width = rect.x_end - rect.x_begin;
  std::vector<int> count(static_cast<size_t>(width * (rect.y_end - rect.y_begin)), 0);
  int last_y = std::numeric_limits<int>::min();
  int last_x_end = std::numeric_limits<int>::min();
  fill_polygon(std::span<const Contour>(contours), rule, rect, [&](int y, int x_begin, int x_end) {
    EXPECT_GE(y, rect.y_begin);
    EXPECT_LT(y, rect.y_end);
    EXPECT_GE(x_begin, rect.x_begin);
    EXPECT_LE(x_end, rect.x_end);
    EXPECT_LT(x_begin, x_end);
    // Rows bottom to top, spans left to right, maximal (not touching).
    EXPECT_TRUE(y > last_y || (y == last_y && x_begin > last_x_end));
    last_y = y;
    last_x_end = x_end;
    if (y < rect.y_begin || y >= rect.y_end) return;
    for (int x = std::max(x_begin, rect.x_begin); x < std::min(x_end, rect.x_end); ++x)
      ++count[static_cast<size_t>((y - rect.y_begin) * width + (x - rect.x_begin))];
  });
  return count;
}

// Compares the scanner with the reference at every pixel centre. With
// exclude_near_edges, centres within rounding distance of an edge are
// skipped (random float vertices); otherwise all are compared (grid vertices,
// where both computations are exact and the tie rule is checked).
int compare_with_reference(const std::vector<Contour>& contours, FillRule rule, PixelRect rect,
                           bool exclude_near_edges) {
  const std::vector<int> count = coverage(contours, rule, rect);
  const int width = rect.x_end - rect.x_begin;
  int mismatches = 0;
  for (int y = rect.y_begin; y < rect.y_end; ++y) {
    for (int x = rect.x_begin; x < rect.x_end; ++x) {
      const ReferenceResult r = reference_at(contours, x + 0.5, y + 0.5);
      if (exclude_near_edges && r.nearest_edge_distance < 1e-6) continue;
      const int filled =
          count[static_cast<size_t>((y - rect.y_begin) * width + (x - rect.x_begin))];
      if (filled != (reference_inside(r, rule) ? 1 : 0)) ++mismatches;
    }
  }
  return mismatches;
}

Contour random_star(std::mt19937& rng, float cx, float cy, float max_radius, int vertices) {
  std::uniform_real_distribution<float> angle_jitter(0.0f, 1.0f);
  std::uniform_real_distribution<float> radius(0.15f * max_radius, max_radius);
  Contour contour;
  const float step = 2.0f * std::numbers::pi_v<float> / static_cast<float>(vertices);
  for (int i = 0; i < vertices; ++i) {
    const float angle = step * (static_cast<float>(i) + angle_jitter(rng));
    const float r = radius(rng);
    contour.push_back({cx + r * std::cos(angle), cy + r * std::sin(angle)});
  }
  return contour;
}

Contour random_scribble(std::mt19937& rng, float low, float high, int vertices) {
  std::uniform_real_distribution<float> coordinate(low, high);
  Contour contour;
  for (int i = 0; i < vertices; ++i) contour.push_back({coordinate(rng), coordinate(rng)});
  return contour;
}

void snap_to_half_grid(std::vector<Contour>& contours) {
  for (Contour& contour : contours)
    for (Vec2& v : contour) v = {std::round(v.x * 2.0f) / 2.0f, std::round(v.y * 2.0f) / 2.0f};
}

std::vector<Contour> random_polygon(std::mt19937& rng, int kind) {
  std::uniform_int_distribution<int> vertex_count(3, 14);
  std::uniform_real_distribution<float> centre(4.0f, 28.0f);
  std::uniform_real_distribution<float> radius(3.0f, 22.0f);
  std::vector<Contour> contours;
  const int contour_count = kind == 3 ? std::uniform_int_distribution<int>(2, 4)(rng) : 1;
  for (int c = 0; c < contour_count; ++c) {
    const int sub_kind = kind == 3 ? std::uniform_int_distribution<int>(0, 2)(rng) : kind;
    if (sub_kind == 2) {
      contours.push_back(random_scribble(rng, -6.0f, 38.0f, vertex_count(rng)));
    } else {
      Contour star = random_star(rng, centre(rng), centre(rng), radius(rng), vertex_count(rng));
      // kind 1: clockwise (reversed) stars, so both orientations are covered.
      if (sub_kind == 1) std::reverse(star.begin(), star.end());
      contours.push_back(star);
    }
  }
  return contours;
}

constexpr PixelRect kTestRect{-3, -2, 35, 33};

TEST(PolygonFill, RandomPolygonsMatchPointInPolygonReference) {
  std::mt19937 rng(20261213);
  for (int trial = 0; trial < 400; ++trial) {
    const int kind = trial % 4;  // star, clockwise star, self-intersecting, multi-contour
    const std::vector<Contour> contours = random_polygon(rng, kind);
    for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
      ASSERT_EQ(compare_with_reference(contours, rule, kTestRect, true), 0)
          << "trial " << trial << " rule " << to_string(rule);
    }
  }
}

TEST(PolygonFill, GridPolygonsMatchReferenceIncludingCentresOnEdges) {
  // Vertices on the half-integer grid put many pixel centres exactly on edges
  // and vertices; there the reference applies the documented tie rule.
  std::mt19937 rng(7);
  int on_edge_centres = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Contour> contours = random_polygon(rng, trial % 4);
    snap_to_half_grid(contours);
    for (int y = kTestRect.y_begin; y < kTestRect.y_end; ++y)
      for (int x = kTestRect.x_begin; x < kTestRect.x_end; ++x)
        if (reference_at(contours, x + 0.5, y + 0.5).nearest_edge_distance == 0) ++on_edge_centres;
    for (FillRule rule : {FillRule::kEvenOdd, FillRule::kNonZero}) {
      ASSERT_EQ(compare_with_reference(contours, rule, kTestRect, false), 0)
          << "trial " << trial << " rule " << to_string(rule);
    }
  }
  EXPECT_GT(on_edge_centres, 1000);  // the tie rule really was exercised
}

TEST(PolygonFill, TieRuleOnAxisAlignedSquare) {
  // Square [0.5, 2.5]^2: centres on the left and bottom edges are inside,
  // those on the right and top edges are outside.
  const std::vector<Contour> square{{{0.5f, 0.5f}, {2.5f, 0.5f}, {2.5f, 2.5f}, {0.5f, 2.5f}}};
  const std::vector<Span> expected{{0, 0, 2}, {1, 0, 2}};
  EXPECT_EQ(polygon_spans(square, FillRule::kEvenOdd, {-5, -5, 10, 10}), expected);
  EXPECT_EQ(polygon_spans(square, FillRule::kNonZero, {-5, -5, 10, 10}), expected);
}

TEST(PolygonFill, SharedEdgesTileWithoutGapsOrOverlap) {
  // A jittered grid of (still convex) quads, each split into two triangles along a random
  // diagonal and given a random orientation: every centre inside the grid is
  // filled exactly once.
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);
  constexpr int kCells = 8;
  constexpr float kCell = 4.0f;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::vector<Vec2>> grid(kCells + 1, std::vector<Vec2>(kCells + 1));
    for (int j = 0; j <= kCells; ++j)
      for (int i = 0; i <= kCells; ++i) {
        const bool border_x = i == 0 || i == kCells, border_y = j == 0 || j == kCells;
        grid[j][i] = {i * kCell + (border_x ? 0.0f : kCell * jitter(rng)),
                      j * kCell + (border_y ? 0.0f : kCell * jitter(rng))};
      }
    const PixelRect rect{0, 0, kCells * static_cast<int>(kCell), kCells * static_cast<int>(kCell)};
    std::vector<int> total(static_cast<size_t>(rect.x_end * rect.y_end), 0);
    for (int j = 0; j < kCells; ++j)
      for (int i = 0; i < kCells; ++i) {
        const Vec2 a = grid[j][i], b = grid[j][i + 1], c = grid[j + 1][i + 1], d = grid[j + 1][i];
        std::vector<Contour> pieces = rng() % 2 ? std::vector<Contour>{{a, b, c}, {a, c, d}}
                                                : std::vector<Contour>{{a, b, d}, {b, c, d}};
        for (Contour& piece : pieces) {
          if (rng() % 2) std::reverse(piece.begin(), piece.end());
          const std::vector<int> count = coverage({piece}, FillRule::kNonZero, rect);
          for (size_t k = 0; k < total.size(); ++k) total[k] += count[k];
        }
      }
    for (size_t k = 0; k < total.size(); ++k) ASSERT_EQ(total[k], 1) << "trial " << trial;
  }
}

std::vector<Contour> pentagram(float cx, float cy, float radius) {
  Contour star;
  for (int i = 0; i < 5; ++i) {
    const float angle = std::numbers::pi_v<float> / 2 +
                        static_cast<float>(2 * i) * 2.0f * std::numbers::pi_v<float> / 5.0f;
    star.push_back({cx + radius * std::cos(angle), cy + radius * std::sin(angle)});
  }
  return {star};
}

bool filled(const std::vector<Contour>& contours, FillRule rule, int x, int y) {
  bool hit = false;
  fill_polygon(std::span<const Contour>(contours), rule, PixelRect{x, y, x + 1, y + 1},
               [&](int, int, int) { hit = true; });
  return hit;
}

TEST(PolygonFill, PentagramCentreDependsOnFillRule) {
  const std::vector<Contour> star = pentagram(16.0f, 16.0f, 12.0f);
  EXPECT_FALSE(filled(star, FillRule::kEvenOdd, 15, 15));
  EXPECT_TRUE(filled(star, FillRule::kNonZero, 15, 15));
  // A point in one of the star's arms is filled under both rules.
  EXPECT_TRUE(filled(star, FillRule::kEvenOdd, 15, 25));
  EXPECT_TRUE(filled(star, FillRule::kNonZero, 15, 25));
}

TEST(PolygonFill, HoleUnderBothRules) {
  const Contour outer{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Contour inner_same{{3, 3}, {7, 3}, {7, 7}, {3, 7}};
  const Contour inner_reversed{{3, 3}, {3, 7}, {7, 7}, {7, 3}};
  // Even-odd: a hole either way. Non-zero: a hole only when reversed.
  EXPECT_FALSE(filled({outer, inner_same}, FillRule::kEvenOdd, 5, 5));
  EXPECT_TRUE(filled({outer, inner_same}, FillRule::kNonZero, 5, 5));
  EXPECT_FALSE(filled({outer, inner_reversed}, FillRule::kNonZero, 5, 5));
  EXPECT_TRUE(filled({outer, inner_reversed}, FillRule::kNonZero, 1, 1));
}

TEST(PolygonFill, HorizontalEdgesAndRectClipping) {
  const std::vector<Contour> rectangle{{{-100, 2}, {100, 2}, {100, 5}, {-100, 5}}};
  const std::vector<Span> spans = polygon_spans(rectangle, FillRule::kEvenOdd, {0, 0, 8, 4});
  const std::vector<Span> expected{{2, 0, 8}, {3, 0, 8}};
  EXPECT_EQ(spans, expected);
}

TEST(PolygonFill, EmptyAndDegenerateInputsProduceNothing) {
  const PixelRect rect{0, 0, 16, 16};
  const std::vector<std::vector<Contour>> cases{
      {},
      {Contour{}},
      {Contour{{3, 3}}},
      {Contour{{3, 3}, {9, 9}}},
      {Contour{{1, 1}, {5, 5}, {9, 9}}},                  // collinear
      {Contour{{1, 1}, {9, 1}, {4, 1}}},                  // horizontal only
      {Contour{{2, 2}, {8, 2}, {8, 8}, {8, 2}, {2, 2}}},  // folded back onto itself
  };
  for (const std::vector<Contour>& contours : cases) {
    EXPECT_TRUE(polygon_spans(contours, FillRule::kEvenOdd, rect).empty());
    EXPECT_TRUE(polygon_spans(contours, FillRule::kNonZero, rect).empty());
  }
  const std::vector<Contour> square{{{0, 0}, {8, 0}, {8, 8}, {0, 8}}};
  EXPECT_TRUE(polygon_spans(square, FillRule::kEvenOdd, {4, 4, 4, 9}).empty());  // empty rect
  EXPECT_TRUE(polygon_spans(square, FillRule::kEvenOdd, {9, 9, 2, 2}).empty());  // inverted
  EXPECT_TRUE(
      polygon_spans(square, FillRule::kEvenOdd, {20, 0, 30, 8}).empty());  // off to the side
}

TEST(PolygonFill, NonFiniteVerticesAreRejected) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (Vec2 bad : {Vec2{nan, 1}, Vec2{1, nan}, Vec2{inf, 1}, Vec2{1, -inf}}) {
    const std::vector<Contour> contours{{{0, 0}, {10, 0}, {10, 10}}, {{0, 0}, bad, {5, 9}}};
    EXPECT_TRUE(polygon_spans(contours, FillRule::kNonZero, {0, 0, 16, 16}).empty());
    PolygonScanner scanner(contours, FillRule::kNonZero, {0, 0, 16, 16});
    EXPECT_EQ(scanner.rejection(), FillRejection::kNonFiniteVertex);
    EXPECT_EQ(trace_polygon_fill(contours, FillRule::kNonZero, {0, 0, 16, 16}).rejection,
              FillRejection::kNonFiniteVertex);
  }
}

TEST(PolygonFill, HugeCoordinatesAreClampedToTheRect) {
  const float max = std::numeric_limits<float>::max();
  const std::vector<std::vector<Contour>> huge{
      {{{-1e30f, -1e30f}, {1e30f, -1e30f}, {0, 1e30f}}},
      {{{-max, -max}, {max, -max}, {max, max}, {-max, max}}},
  };
  const PixelRect rect{-7, -5, 25, 19};
  for (const std::vector<Contour>& contours : huge) {
    const std::vector<int> count = coverage(contours, FillRule::kNonZero, rect);
    for (int c : count) EXPECT_EQ(c, 1);
  }
  // A sliver a few pixels wide but 1e30 tall: only the rect's rows are visited.
  const std::vector<Contour> sliver{{{2, -1e30f}, {5, -1e30f}, {5, 1e30f}, {2, 1e30f}}};
  const PixelRect tall{0, -1000000000, 8, 1000000000};
  PolygonScanner scanner(sliver, FillRule::kEvenOdd, {0, 0, 8, 8});
  int rows = 0;
  while (scanner.next_scanline()) ++rows;
  EXPECT_EQ(rows, 8);
  // Rows far outside the polygon's touched range are skipped, not iterated.
  const std::vector<Contour> far_apart{{{0, -5e6f}, {4, -5e6f}, {4, -5e6f + 2}},
                                       {{0, 5e6f}, {4, 5e6f}, {4, 5e6f + 2}}};
  PolygonScanner sparse(far_apart, FillRule::kEvenOdd, tall);
  rows = 0;
  while (sparse.next_scanline()) ++rows;
  EXPECT_EQ(rows, 4);
}

TEST(PolygonFill, TraceRecordsEdgeTableAndScanlines) {
  // Counter-clockwise triangle (2,1) (10,1) (6,9).
  const std::vector<Contour> triangle{{{2, 1}, {10, 1}, {6, 9}}};
  const PixelRect rect{0, 0, 16, 16};
  const PolygonFillTrace trace = trace_polygon_fill(triangle, FillRule::kEvenOdd, rect);
  EXPECT_EQ(trace.rejection, FillRejection::kNone);
  ASSERT_EQ(trace.edge_table.size(), 2u);  // the horizontal edge is dropped
  for (const ScanEdge& edge : trace.edge_table) {
    EXPECT_EQ(edge.first_row, 1);
    EXPECT_EQ(edge.end_row, 9);
    EXPECT_EQ(edge.y_max, 9.0);
  }
  // Edge 1 (10,1)->(6,9) goes up (winding -1), edge 2 (6,9)->(2,1) goes down.
  EXPECT_EQ(trace.edge_table[0].vertex, 1);
  EXPECT_EQ(trace.edge_table[0].x_at_y_min, 10.0);
  EXPECT_EQ(trace.edge_table[0].inverse_slope, -0.5);
  EXPECT_EQ(trace.edge_table[0].winding, -1);
  EXPECT_EQ(trace.edge_table[1].x_at_y_min, 2.0);
  EXPECT_EQ(trace.edge_table[1].inverse_slope, 0.5);
  EXPECT_EQ(trace.edge_table[1].winding, 1);
  ASSERT_EQ(trace.scanlines.size(), 8u);
  const ScanlineStep& first = trace.scanlines.front();
  EXPECT_EQ(first.y, 1);
  ASSERT_EQ(first.crossings.size(), 2u);
  EXPECT_EQ(first.active_edges, (std::vector<int>{1, 0}));  // sorted by x
  EXPECT_EQ(first.crossings[0].x, 2.25);
  EXPECT_EQ(first.crossings[1].x, 9.75);
  EXPECT_EQ(first.crossings[0].winding_after, 1);
  EXPECT_TRUE(first.crossings[0].inside_after);
  EXPECT_FALSE(first.crossings[1].inside_after);
  EXPECT_EQ(first.spans, (std::vector<Span>{{1, 2, 10}}));
  // The trace's spans are exactly the fast path's.
  std::vector<Span> traced;
  for (const ScanlineStep& step : trace.scanlines)
    traced.insert(traced.end(), step.spans.begin(), step.spans.end());
  EXPECT_EQ(traced, polygon_spans(triangle, FillRule::kEvenOdd, rect));
}

}  // namespace
}  // namespace candela::raster
