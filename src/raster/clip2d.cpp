#include "raster/clip2d.hpp"

#include <algorithm>
#include <cmath>

namespace candela::raster {
namespace {

bool is_finite(Vec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

uint8_t outcode_double(Vec2d p, const ClipWindow& w) {
  uint8_t code = kOutcodeInside;
  if (p.x < w.xmin) code |= kOutcodeLeft;
  if (p.x > w.xmax) code |= kOutcodeRight;
  if (p.y < w.ymin) code |= kOutcodeBottom;
  if (p.y > w.ymax) code |= kOutcodeTop;
  return code;
}

// Rounding (double → float, or the intersection arithmetic) may leave a clipped
// endpoint an ulp outside; the contract is "inside the window", so clamp.
Vec2 clamp_to_window(Vec2d p, const ClipWindow& w) {
  return {std::clamp(static_cast<float>(p.x), w.xmin, w.xmax),
          std::clamp(static_cast<float>(p.y), w.ymin, w.ymax)};
}

Segment2 to_segment(Vec2d a, Vec2d b, const ClipWindow& w) {
  return {clamp_to_window(a, w), clamp_to_window(b, w)};
}

// The point where the line through a and b meets the edge. The edge coordinate
// is set exactly, so a clipped endpoint's outcode bit for that edge is cleared
// for good; the other coordinate is interpolated from the endpoint nearer the
// edge, which keeps it accurate when the far endpoint is huge (1e30): the
// correction added is then small, so there is no cancellation.
Vec2d point_on_edge(Vec2d a, Vec2d b, WindowEdge edge, const ClipWindow& w) {
  const bool vertical_edge = edge == WindowEdge::kLeft || edge == WindowEdge::kRight;
  const double value = edge == WindowEdge::kLeft     ? w.xmin
                       : edge == WindowEdge::kRight  ? w.xmax
                       : edge == WindowEdge::kBottom ? w.ymin
                                                     : w.ymax;
  // u: coordinate across the edge, v: coordinate along it.
  double ua = vertical_edge ? a.x : a.y, va = vertical_edge ? a.y : a.x;
  double ub = vertical_edge ? b.x : b.y, vb = vertical_edge ? b.y : b.x;
  if (std::abs(value - ub) < std::abs(value - ua)) std::swap(ua, ub), std::swap(va, vb);
  // The callers only ask for edges the segment crosses, so ub != ua; the guard
  // keeps a NaN out should that ever change.
  const double v = ub == ua ? va : va + (vb - va) * ((value - ua) / (ub - ua));
  return vertical_edge ? Vec2d{value, v} : Vec2d{v, value};
}

// The first edge (left, right, bottom, top) whose bit is set in `code`.
WindowEdge first_edge(uint8_t code) {
  if (code & kOutcodeLeft) return WindowEdge::kLeft;
  if (code & kOutcodeRight) return WindowEdge::kRight;
  if (code & kOutcodeBottom) return WindowEdge::kBottom;
  return WindowEdge::kTop;
}

std::optional<Segment2> cohen_sutherland(Segment2 segment, const ClipWindow& window,
                                         CohenSutherlandTrace* trace) {
  auto record = [&](CohenSutherlandAction action, Vec2d a, Vec2d b, uint8_t code_a,
                    uint8_t code_b) -> CohenSutherlandStep* {
    if (!trace) return nullptr;
    trace->steps.push_back({action, {Vec2(a), Vec2(b)}, code_a, code_b, -1, WindowEdge::kNone, {}});
    return &trace->steps.back();
  };
  const Vec2d a0(segment.p0), b0(segment.p1);
  if (!is_valid_window(window) || !is_finite(segment.p0) || !is_finite(segment.p1)) {
    record(CohenSutherlandAction::kRejectInvalid, a0, b0, 0, 0);
    return std::nullopt;
  }
  Vec2d a = a0, b = b0;
  uint8_t code_a = outcode_double(a, window), code_b = outcode_double(b, window);
  for (int step = 0;; ++step) {
    if ((code_a | code_b) == 0) {
      record(CohenSutherlandAction::kTrivialAccept, a, b, code_a, code_b);
      // Unclipped endpoints are returned bit-exactly (they are inside already).
      Segment2 result = to_segment(a, b, window);
      if (a == a0) result.p0 = segment.p0;
      if (b == b0) result.p1 = segment.p1;
      return result;
    }
    if (code_a & code_b) {
      record(CohenSutherlandAction::kTrivialReject, a, b, code_a, code_b);
      return std::nullopt;
    }
    if (step == kCohenSutherlandMaxSteps) {
      record(CohenSutherlandAction::kRejectStepLimit, a, b, code_a, code_b);
      return std::nullopt;
    }
    // Move an outside endpoint onto the first edge it lies beyond.
    const int endpoint = code_a ? 0 : 1;
    const WindowEdge edge = first_edge(endpoint == 0 ? code_a : code_b);
    // Intersections come from the original segment, not the shortened one, so
    // errors do not accumulate over successive subdivisions.
    const Vec2d moved = point_on_edge(a0, b0, edge, window);
    if (CohenSutherlandStep* s =
            record(CohenSutherlandAction::kClipEndpoint, a, b, code_a, code_b)) {
      s->endpoint = endpoint;
      s->edge = edge;
      s->new_point = Vec2(moved);
    }
    if (endpoint == 0) {
      a = moved;
      code_a = outcode_double(a, window);
    } else {
      b = moved;
      code_b = outcode_double(b, window);
    }
  }
}

// Parameters near 1 lose their low digits (1 − 1e-29 == 1 in double), which for
// a segment with one huge endpoint can pick the wrong entering edge. Running
// from the nearer endpoint keeps the parameters that matter near 0, where
// double has digits to spare. Ordinary segments (ratio below 2^20) keep their
// direction, so traces read as the textbook describes.
bool far_endpoint_first(Segment2 s, const ClipWindow& w) {
  const double cx = 0.5 * (double(w.xmin) + w.xmax), cy = 0.5 * (double(w.ymin) + w.ymax);
  const double extent = 1.0 + (double(w.xmax) - w.xmin) + (double(w.ymax) - w.ymin);
  auto reach = [&](Vec2 p) { return std::max(std::abs(p.x - cx), std::abs(p.y - cy)) + extent; };
  return reach(s.p0) > double(1 << 20) * reach(s.p1);
}

std::optional<Segment2> liang_barsky(Segment2 segment, const ClipWindow& window,
                                     LiangBarskyTrace* trace) {
  if (!is_valid_window(window) || !is_finite(segment.p0) || !is_finite(segment.p1)) {
    if (trace) trace->invalid_input = true;
    return std::nullopt;
  }
  const bool reversed = far_endpoint_first(segment, window);
  if (reversed) std::swap(segment.p0, segment.p1);
  if (trace) trace->reversed = reversed;
  const Vec2d a(segment.p0), b(segment.p1);
  const Vec2d d = b - a;
  // Edge i keeps the points with p[i]·t ≤ q[i].
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - window.xmin, window.xmax - a.x, a.y - window.ymin, window.ymax - a.y};
  double t_enter = 0, t_leave = 1;
  int enter_edge = -1, leave_edge = -1;
  for (int i = 0; i < 4; ++i) {
    LiangBarskyStep step{static_cast<WindowEdge>(i),
                         LiangBarskyAction::kParallelInside,
                         p[i],
                         q[i],
                         0,
                         t_enter,
                         t_leave,
                         t_enter,
                         t_leave,
                         false};
    if (p[i] == 0) {
      if (q[i] < 0) step.action = LiangBarskyAction::kParallelOutside;
    } else {
      step.t = q[i] / p[i];
      step.action = p[i] < 0 ? LiangBarskyAction::kEntering : LiangBarskyAction::kLeaving;
      if (p[i] < 0 && step.t > t_enter) t_enter = step.t, enter_edge = i;
      if (p[i] > 0 && step.t < t_leave) t_leave = step.t, leave_edge = i;
    }
    step.t_enter = t_enter;
    step.t_leave = t_leave;
    step.empty = step.action == LiangBarskyAction::kParallelOutside || t_enter > t_leave;
    if (trace) trace->steps.push_back(step);
    if (step.empty) return std::nullopt;
  }
  // The parameters decide visibility; the points themselves are computed on
  // the edge that set each parameter, exactly as Cohen–Sutherland does.
  auto point_at = [&](int edge, Vec2d unclipped) {
    return edge < 0 ? unclipped : point_on_edge(a, b, static_cast<WindowEdge>(edge), window);
  };
  Segment2 result = to_segment(point_at(enter_edge, a), point_at(leave_edge, b), window);
  if (enter_edge < 0) result.p0 = segment.p0;
  if (leave_edge < 0) result.p1 = segment.p1;
  if (reversed) std::swap(result.p0, result.p1);
  return result;
}

}  // namespace

bool is_valid_window(const ClipWindow& w) {
  // The comparisons are false for NaN, so NaN bounds are invalid as well.
  return std::isfinite(w.xmin) && std::isfinite(w.xmax) && std::isfinite(w.ymin) &&
         std::isfinite(w.ymax) && w.xmin <= w.xmax && w.ymin <= w.ymax;
}

uint8_t compute_outcode(Vec2 p, const ClipWindow& window) {
  if (!is_finite(p)) return kOutcodeLeft | kOutcodeRight | kOutcodeBottom | kOutcodeTop;
  return outcode_double(Vec2d(p), window);
}

bool clip_point(Vec2 p, const ClipWindow& window) {
  return is_valid_window(window) && compute_outcode(p, window) == kOutcodeInside;
}

std::optional<Segment2> clip_line_cohen_sutherland(Segment2 segment, const ClipWindow& window) {
  return cohen_sutherland(segment, window, nullptr);
}

std::optional<Segment2> clip_line_liang_barsky(Segment2 segment, const ClipWindow& window) {
  return liang_barsky(segment, window, nullptr);
}

CohenSutherlandTrace trace_line_cohen_sutherland(Segment2 segment, const ClipWindow& window) {
  CohenSutherlandTrace trace;
  trace.result = cohen_sutherland(segment, window, &trace);
  return trace;
}

LiangBarskyTrace trace_line_liang_barsky(Segment2 segment, const ClipWindow& window) {
  LiangBarskyTrace trace;
  trace.result = liang_barsky(segment, window, &trace);
  return trace;
}

std::vector<std::vector<Vec2>> clip_polyline(std::span<const Vec2> points,
                                             const ClipWindow& window) {
  std::vector<std::vector<Vec2>> pieces;
  if (points.size() == 1) {
    if (clip_point(points[0], window)) pieces.push_back({points[0]});
    return pieces;
  }
  // `open`: the last piece ends at points[i], unclipped, so segment i continues it.
  bool open = false;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    std::optional<Segment2> visible = liang_barsky({points[i], points[i + 1]}, window, nullptr);
    if (!visible) {
      open = false;
      continue;
    }
    if (!open) pieces.push_back({visible->p0});
    if (!(visible->p1 == pieces.back().back())) pieces.back().push_back(visible->p1);
    open = visible->p1 == points[i + 1];
  }
  return pieces;
}

}  // namespace candela::raster
