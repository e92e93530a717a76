#include "raster/clip2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace candela::raster {
namespace {

constexpr ClipWindow kWindow{-2.0f, 1.0f, 6.0f, 5.0f};
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool inside(Vec2 p, const ClipWindow& w) {
  return p.x >= w.xmin && p.x <= w.xmax && p.y >= w.ymin && p.y <= w.ymax;
}

// Both algorithms on one input; the result they agree on.
std::optional<Segment2> clip_both(Segment2 s, const ClipWindow& w = kWindow) {
  auto cs = clip_line_cohen_sutherland(s, w);
  auto lb = clip_line_liang_barsky(s, w);
  EXPECT_EQ(cs.has_value(), lb.has_value());
  if (cs && lb) {
    EXPECT_NEAR(cs->p0.x, lb->p0.x, 1e-5f);
    EXPECT_NEAR(cs->p0.y, lb->p0.y, 1e-5f);
    EXPECT_NEAR(cs->p1.x, lb->p1.x, 1e-5f);
    EXPECT_NEAR(cs->p1.y, lb->p1.y, 1e-5f);
  }
  return lb;
}

TEST(Clip2d, PointInsideOnBoundaryOutsideAndNonFinite) {
  EXPECT_TRUE(clip_point({0, 2}, kWindow));
  EXPECT_TRUE(clip_point({-2, 1}, kWindow));  // corner
  EXPECT_TRUE(clip_point({6, 3}, kWindow));   // edge
  EXPECT_FALSE(clip_point({6.0001f, 3}, kWindow));
  EXPECT_FALSE(clip_point({0, 0.999f}, kWindow));
  EXPECT_FALSE(clip_point({kNaN, 2}, kWindow));
  EXPECT_FALSE(clip_point({0, kInf}, kWindow));
  EXPECT_FALSE(clip_point({0, 2}, ClipWindow{1, 1, 0, 2}));  // inverted window
  EXPECT_EQ(compute_outcode({-3, 6}, kWindow), kOutcodeLeft | kOutcodeTop);
  EXPECT_EQ(compute_outcode({7, 0}, kWindow), kOutcodeRight | kOutcodeBottom);
}

TEST(Clip2d, GenericCrossingSegment) {
  auto r = clip_both({{-4, 3}, {8, 3}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->p0, Vec2(-2, 3));
  EXPECT_EQ(r->p1, Vec2(6, 3));
  auto d = clip_both({{-3, 0}, {7, 10}});  // y = x + 3
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->p0.x, -2, 1e-6);
  EXPECT_NEAR(d->p0.y, 1, 1e-6);
  EXPECT_NEAR(d->p1.x, 2, 1e-6);
  EXPECT_NEAR(d->p1.y, 5, 1e-6);
}

TEST(Clip2d, DegenerateCases) {
  // A point segment inside, on a corner, outside.
  EXPECT_EQ(clip_both({{1, 2}, {1, 2}}), (Segment2{{1, 2}, {1, 2}}));
  EXPECT_EQ(clip_both({{6, 5}, {6, 5}}), (Segment2{{6, 5}, {6, 5}}));
  EXPECT_FALSE(clip_both({{7, 2}, {7, 2}}));
  // Vertical and horizontal, through and beside.
  EXPECT_EQ(clip_both({{0, -10}, {0, 10}}), (Segment2{{0, 1}, {0, 5}}));
  EXPECT_EQ(clip_both({{10, 4}, {-10, 4}}), (Segment2{{6, 4}, {-2, 4}}));
  EXPECT_FALSE(clip_both({{-2.5f, -10}, {-2.5f, 10}}));
  // Lying exactly on a window edge (closed window: visible).
  EXPECT_EQ(clip_both({{-2, -3}, {-2, 9}}), (Segment2{{-2, 1}, {-2, 5}}));
  EXPECT_EQ(clip_both({{-9, 5}, {9, 5}}), (Segment2{{-2, 5}, {6, 5}}));
  // Touching the corner (6, 5) only.
  auto corner = clip_both({{5, 6}, {7, 4}});
  ASSERT_TRUE(corner);
  EXPECT_EQ(corner->p0, Vec2(6, 5));
  EXPECT_EQ(corner->p1, Vec2(6, 5));
  // Passing just beyond the corner.
  EXPECT_FALSE(clip_both({{5, 6.01f}, {7, 4.01f}}));
  // Far outside, and straddling two outside regions without entering.
  EXPECT_FALSE(clip_both({{100, 100}, {200, 50}}));
  EXPECT_FALSE(clip_both({{-3, 4}, {0, 10}}));
}

TEST(Clip2d, HugeAndNonFiniteInput) {
  auto r = clip_both({{-1e30f, 3}, {1e30f, 3}});
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, (Segment2{{-2, 3}, {6, 3}}));
  auto ray = clip_both({{1, 2}, {1e30f, 2e30f}});
  ASSERT_TRUE(ray);
  EXPECT_EQ(ray->p0, Vec2(1, 2));
  EXPECT_NEAR(ray->p1.x, 2.5f, 1e-5);
  EXPECT_EQ(ray->p1.y, 5);
  float big = std::numeric_limits<float>::max();
  EXPECT_TRUE(clip_both({{-big, 2}, {big, 2}}));
  EXPECT_FALSE(clip_both({{-big, -big}, {-big, big}}));
  for (Segment2 s : {Segment2{{kNaN, 0}, {1, 2}}, Segment2{{0, 2}, {1, kNaN}},
                     Segment2{{-kInf, 3}, {kInf, 3}}, Segment2{{kNaN, kNaN}, {kNaN, kNaN}}}) {
    EXPECT_FALSE(clip_both(s));
  }
  EXPECT_FALSE(clip_both({{0, 2}, {1, 2}}, ClipWindow{kNaN, 0, 10, 10}));
  // Zero-size window: a point.
  EXPECT_EQ(clip_both({{0, 0}, {2, 2}}, ClipWindow{1, 1, 1, 1}), (Segment2{{1, 1}, {1, 1}}));
}

TEST(Clip2d, CohenSutherlandTraceRecordsSubdivisions) {
  auto trace = trace_line_cohen_sutherland({{-4, 3}, {8, 3}}, kWindow);
  ASSERT_EQ(trace.steps.size(), 3u);
  EXPECT_EQ(trace.steps[0].action, CohenSutherlandAction::kClipEndpoint);
  EXPECT_EQ(trace.steps[0].outcode0, kOutcodeLeft);
  EXPECT_EQ(trace.steps[0].outcode1, kOutcodeRight);
  EXPECT_EQ(trace.steps[0].endpoint, 0);
  EXPECT_EQ(trace.steps[0].edge, WindowEdge::kLeft);
  EXPECT_EQ(trace.steps[0].new_point, Vec2(-2, 3));
  EXPECT_EQ(trace.steps[1].endpoint, 1);
  EXPECT_EQ(trace.steps[1].edge, WindowEdge::kRight);
  EXPECT_EQ(trace.steps[1].segment.p0, Vec2(-2, 3));
  EXPECT_EQ(trace.steps[2].action, CohenSutherlandAction::kTrivialAccept);
  EXPECT_EQ(trace.result, clip_line_cohen_sutherland({{-4, 3}, {8, 3}}, kWindow));
  auto reject = trace_line_cohen_sutherland({{-5, 0}, {-3, 9}}, kWindow);
  ASSERT_EQ(reject.steps.size(), 1u);
  EXPECT_EQ(reject.steps[0].action, CohenSutherlandAction::kTrivialReject);
  EXPECT_FALSE(reject.result);
}

TEST(Clip2d, LiangBarskyTraceRecordsParameters) {
  auto trace = trace_line_liang_barsky({{-4, 3}, {8, 3}}, kWindow);  // d = (12, 0)
  ASSERT_EQ(trace.steps.size(), 4u);
  EXPECT_EQ(trace.steps[0].edge, WindowEdge::kLeft);
  EXPECT_EQ(trace.steps[0].action, LiangBarskyAction::kEntering);
  EXPECT_DOUBLE_EQ(trace.steps[0].p, -12);
  EXPECT_DOUBLE_EQ(trace.steps[0].q, -2);
  EXPECT_DOUBLE_EQ(trace.steps[0].t_enter, 2.0 / 12);
  EXPECT_EQ(trace.steps[1].action, LiangBarskyAction::kLeaving);
  EXPECT_DOUBLE_EQ(trace.steps[1].t_leave_before, 1);
  EXPECT_DOUBLE_EQ(trace.steps[1].t_leave, 10.0 / 12);
  EXPECT_EQ(trace.steps[2].action, LiangBarskyAction::kParallelInside);
  EXPECT_EQ(trace.result, clip_line_liang_barsky({{-4, 3}, {8, 3}}, kWindow));
  auto reject = trace_line_liang_barsky({{-4, 0}, {8, 0}}, kWindow);
  ASSERT_EQ(reject.steps.size(), 3u);  // stops at the bottom edge
  EXPECT_EQ(reject.steps[2].action, LiangBarskyAction::kParallelOutside);
  EXPECT_TRUE(reject.steps[2].empty);
  EXPECT_FALSE(reject.result);
  EXPECT_TRUE(trace_line_liang_barsky({{kNaN, 0}, {1, 1}}, kWindow).invalid_input);
}

TEST(Clip2d, PolylineSplitsIntoVisiblePieces) {
  // In, out, back in through a corner region, and a final inside vertex.
  std::vector<Vec2> line{{0, 2}, {2, 2}, {10, 2}, {10, 4}, {4, 4}, {4, 3}};
  auto pieces = clip_polyline(line, kWindow);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0], (std::vector<Vec2>{{0, 2}, {2, 2}, {6, 2}}));
  EXPECT_EQ(pieces[1], (std::vector<Vec2>{{6, 4}, {4, 4}, {4, 3}}));
  // Entirely outside, empty, single point inside / outside, NaN vertex breaks.
  EXPECT_TRUE(clip_polyline(std::vector<Vec2>{{10, 10}, {20, 10}}, kWindow).empty());
  EXPECT_TRUE(clip_polyline({}, kWindow).empty());
  EXPECT_EQ(clip_polyline(std::vector<Vec2>{{1, 2}}, kWindow).size(), 1u);
  EXPECT_TRUE(clip_polyline(std::vector<Vec2>{{10, 2}}, kWindow).empty());
  auto broken =
      clip_polyline(std::vector<Vec2>{{0, 2}, {1, 2}, {kNaN, 2}, {2, 3}, {3, 3}}, kWindow);
  ASSERT_EQ(broken.size(), 2u);
  EXPECT_EQ(broken[0], (std::vector<Vec2>{{0, 2}, {1, 2}}));
  EXPECT_EQ(broken[1], (std::vector<Vec2>{{2, 3}, {3, 3}}));
  // Touching the window at a corner only gives a one-point piece.
  auto touch = clip_polyline(std::vector<Vec2>{{5, 6}, {7, 4}}, kWindow);
  ASSERT_EQ(touch.size(), 1u);
  EXPECT_EQ(touch[0], (std::vector<Vec2>{{6, 5}}));
}

// ---- Property test ----------------------------------------------------------

struct Interval {
  long double lo = 0, hi = 1;
};

// Brute-force reference written independently of Liang–Barsky's p/q form: the
// slab method in long double. The parameter runs from `a`, which the caller
// chooses as the endpoint nearer the window so huge far endpoints do not cost
// precision.
Interval reference_interval(Vec2 a, Vec2 b, const ClipWindow& w) {
  Interval r;
  const long double lo[2] = {w.xmin, w.ymin}, hi[2] = {w.xmax, w.ymax};
  const long double origin[2] = {a.x, a.y};
  const long double delta[2] = {static_cast<long double>(b.x) - a.x,
                                static_cast<long double>(b.y) - a.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == 0) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) r.lo = 1, r.hi = 0;
      continue;
    }
    long double t0 = (lo[axis] - origin[axis]) / delta[axis];
    long double t1 = (hi[axis] - origin[axis]) / delta[axis];
    if (t0 > t1) std::swap(t0, t1);
    r.lo = std::max(r.lo, t0);
    r.hi = std::min(r.hi, t1);
  }
  return r;
}

class SegmentGenerator {
 public:
  explicit SegmentGenerator(const ClipWindow& w) : window_(w) {}

  Segment2 next() {
    switch (pick(0, 7)) {
      case 0: {  // degenerate point
        Vec2 p = point();
        return {p, p};
      }
      case 1: {  // vertical
        Vec2 a = point(), b = point();
        return {a, {a.x, b.y}};
      }
      case 2: {  // horizontal
        Vec2 a = point(), b = point();
        return {a, {b.x, a.y}};
      }
      case 3:  // both endpoints snapped onto edges / corners
        return {boundary_point(), boundary_point()};
      case 4:  // one on the boundary, one anywhere
        return {boundary_point(), point()};
      case 5: {  // huge: a near point and a far one 1e30 away, either order
        Vec2 a = point();
        double angle = real(0, 6.283185307179586);
        Vec2 far{static_cast<float>(a.x + 1e30 * std::cos(angle)),
                 static_cast<float>(a.y + 1e30 * std::sin(angle))};
        return pick(0, 1) ? Segment2{a, far} : Segment2{far, a};
      }
      case 6: {  // far outside, both beyond one side
        float side = pick(0, 1) ? 1.0f : -1.0f;
        float offset = static_cast<float>(real(1e3, 1e30));
        return {{side * offset, static_cast<float>(real(-1e3, 1e3))},
                {side * offset * 2, static_cast<float>(real(-1e3, 1e3))}};
      }
      default:
        return {point(), point()};
    }
  }

 private:
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  // Mostly near the window, sometimes on integer coordinates (exact ties).
  Vec2 point() {
    if (pick(0, 3) == 0) return {static_cast<float>(pick(-5, 9)), static_cast<float>(pick(-2, 8))};
    return {static_cast<float>(real(-8, 12)), static_cast<float>(real(-5, 11))};
  }
  Vec2 boundary_point() {
    Vec2 p = point();
    switch (pick(0, 5)) {
      case 0:
        p.x = window_.xmin;
        break;
      case 1:
        p.x = window_.xmax;
        break;
      case 2:
        p.y = window_.ymin;
        break;
      case 3:
        p.y = window_.ymax;
        break;
      case 4:
        p = {window_.xmin, window_.ymax};
        break;
      default:
        p = {window_.xmax, window_.ymin};
        break;
    }
    return p;
  }

  ClipWindow window_;
  std::mt19937 rng_{20260813};
};

Vec2 lerp_ld(Vec2 a, Vec2 b, long double t) {
  return {static_cast<float>(a.x + (static_cast<long double>(b.x) - a.x) * t),
          static_cast<float>(a.y + (static_cast<long double>(b.y) - a.y) * t)};
}

float distance(Vec2 a, Vec2 b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(Clip2dProperty, AlgorithmsAgreeWithReferenceOn100kSegments) {
  SegmentGenerator generator(kWindow);
  constexpr int kCases = 120000;
  constexpr float kTolerance = 1e-4f;  // coordinates here are O(10); float ulp ~1e-6
  int visible_count = 0, grazing_count = 0;
  for (int i = 0; i < kCases; ++i) {
    const Segment2 s = generator.next();
    auto cs = clip_line_cohen_sutherland(s, kWindow);
    auto lb = clip_line_liang_barsky(s, kWindow);
    ASSERT_EQ(cs.has_value(), lb.has_value()) << i;
    // Reference, parameterised from the endpoint nearer the window centre.
    const bool swap = distance(s.p1, {2, 3}) < distance(s.p0, {2, 3});
    const Vec2 a = swap ? s.p1 : s.p0, b = swap ? s.p0 : s.p1;
    const Interval ref = reference_interval(a, b, kWindow);
    const long double length =
        std::hypot(static_cast<long double>(b.x) - a.x, static_cast<long double>(b.y) - a.y);
    // Signed visible length (negative: the gap by which it misses). Only cases
    // that graze the window within rounding may decide either way.
    const long double margin = (ref.hi - ref.lo) * length;
    const bool ref_visible = ref.lo <= ref.hi;
    const bool grazing = margin != 0 && std::abs(margin) < 1e-4L;
    grazing_count += grazing;
    if (!grazing) {
      ASSERT_EQ(lb.has_value(), ref_visible) << i << " margin " << static_cast<double>(margin);
    }
    if (!cs) continue;
    ++visible_count;
    for (const auto& r : {*cs, *lb}) {
      ASSERT_TRUE(inside(r.p0, kWindow) && inside(r.p1, kWindow)) << i;
      if (grazing && !ref_visible) continue;
      Vec2 ref0 = lerp_ld(a, b, ref.lo), ref1 = lerp_ld(a, b, ref.hi);
      if (swap) std::swap(ref0, ref1);
      ASSERT_LT(distance(r.p0, ref0), kTolerance)
          << i << " (" << s.p0.x << "," << s.p0.y << ")-(" << s.p1.x << "," << s.p1.y << ") got ("
          << r.p0.x << "," << r.p0.y << ")-(" << r.p1.x << "," << r.p1.y << ")";
      ASSERT_LT(distance(r.p1, ref1), kTolerance) << i;
    }
    // Dense sampling: every sample of the original segment strictly inside the
    // window (margin 1e-3) lies on the clipped segment. Every 50th case only.
    if (i % 50 == 0 && length < 1e6) {
      for (int k = 0; k <= 64; ++k) {
        Vec2 q = lerp_ld(s.p0, s.p1, k / 64.0L);
        if (q.x < kWindow.xmin + 1e-3f || q.x > kWindow.xmax - 1e-3f ||
            q.y < kWindow.ymin + 1e-3f || q.y > kWindow.ymax - 1e-3f)
          continue;
        float along = distance(cs->p0, q) + distance(q, cs->p1) - distance(cs->p0, cs->p1);
        ASSERT_LT(along, 1e-3f) << i << " sample " << k;
      }
    }
  }
  // The generator must exercise both outcomes, and grazing must stay rare.
  EXPECT_GT(visible_count, kCases / 5);
  EXPECT_LT(visible_count, kCases * 4 / 5);
  EXPECT_LT(grazing_count, kCases / 100);
}

}  // namespace
}  // namespace candela::raster
