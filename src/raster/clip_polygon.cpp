#include "raster/clip_polygon.hpp"

#include <cmath>

namespace candela::raster {
namespace {

bool all_finite(std::span<const Vec2> points) {
  for (Vec2 p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  return true;
}

// Twice the signed area of (a, b, p): ≥ 0 when p is on the left of a→b.
double side(Vec2d a, Vec2d b, Vec2d p) {
  return cross(b - a, p - a);
}

// One Sutherland–Hodgman stage: keep the part of `input` left of a→b.
void clip_against_edge(const std::vector<Vec2d>& input, Vec2d a, Vec2d b,
                       std::vector<Vec2d>& output) {
  output.clear();
  if (input.empty()) return;
  Vec2d previous = input.back();
  double previous_side = side(a, b, previous);
  for (Vec2d current : input) {
    const double current_side = side(a, b, current);
    const bool current_in = current_side >= 0, previous_in = previous_side >= 0;
    if (current_in != previous_in) {
      // Interpolate from the inside vertex so shared edges clip identically.
      const Vec2d in = current_in ? current : previous, out = current_in ? previous : current;
      const double in_side = current_in ? current_side : previous_side;
      const double out_side = current_in ? previous_side : current_side;
      Vec2d crossing = in + (out - in) * (in_side / (in_side - out_side));
      // Project the result back onto the edge's line: with huge vertices the
      // interpolation above cancels badly (1e30 − 1e30), while the distance
      // to the line, computed from the window's modest coordinates, does not.
      const Vec2d edge = b - a;
      crossing -= Vec2d{-edge.y, edge.x} * (side(a, b, crossing) / dot(edge, edge));
      output.push_back(crossing);
    }
    if (current_in) output.push_back(current);
    previous = current;
    previous_side = current_side;
  }
}

std::vector<Vec2> finish(const std::vector<Vec2d>& clipped) {
  std::vector<Vec2> result;
  for (Vec2d p : clipped) {
    Vec2 q(p);
    if (result.empty() || !(result.back() == q)) result.push_back(q);
  }
  while (result.size() > 1 && result.back() == result.front()) result.pop_back();
  // Fewer than 3 vertices, or collinear ones: the polygon only touches the window.
  if (result.size() < 3 || polygon_signed_area(result) == 0) result.clear();
  return result;
}

std::vector<Vec2> sutherland_hodgman(std::span<const Vec2> polygon, std::span<const Vec2> window,
                                     SutherlandHodgmanTrace* trace) {
  if (polygon.size() < 3 || !all_finite(polygon) || !is_convex_ccw(window)) {
    if (trace) trace->invalid_input = true;
    return {};
  }
  std::vector<Vec2d> current(polygon.size()), next;
  for (size_t i = 0; i < polygon.size(); ++i) current[i] = Vec2d(polygon[i]);
  for (size_t i = 0; i < window.size(); ++i) {
    const Vec2d a(window[i]), b(window[(i + 1) % window.size()]);
    clip_against_edge(current, a, b, next);
    std::swap(current, next);
    if (trace) {
      auto& stage = trace->after_edge.emplace_back();
      for (Vec2d p : current) stage.push_back(Vec2(p));
    }
  }
  return finish(current);
}

}  // namespace

bool is_convex_ccw(std::span<const Vec2> polygon) {
  if (!all_finite(polygon)) return false;
  // Repeated vertices would hide the turn between their neighbours: drop them.
  std::vector<Vec2d> v;
  for (Vec2 p : polygon) {
    if (v.empty() || !(v.back() == Vec2d(p))) v.push_back(Vec2d(p));
  }
  while (v.size() > 1 && v.back() == v.front()) v.pop_back();
  const size_t n = v.size();
  if (n < 3) return false;
  // Every turn must be left or straight (never back); the turns must add up
  // to one full revolution, which rules out star-shaped loops winding twice.
  double total_turn = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2d u = v[(i + 1) % n] - v[i], w = v[(i + 2) % n] - v[(i + 1) % n];
    const double turn_sine = cross(u, w), turn_cosine = dot(u, w);
    if (turn_sine < 0 || (turn_sine == 0 && turn_cosine < 0)) return false;
    total_turn += std::atan2(turn_sine, turn_cosine);
  }
  return polygon_signed_area(polygon) > 0 && total_turn < 2 * 3.14159265358979 + 1e-6;
}

std::vector<Vec2> window_polygon(const ClipWindow& w) {
  return {{w.xmin, w.ymin}, {w.xmax, w.ymin}, {w.xmax, w.ymax}, {w.xmin, w.ymax}};
}

std::vector<Vec2> clip_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                  std::span<const Vec2> convex_window) {
  return sutherland_hodgman(polygon, convex_window, nullptr);
}

std::vector<Vec2> clip_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                  const ClipWindow& window) {
  if (!is_valid_window(window)) return {};
  return sutherland_hodgman(polygon, window_polygon(window), nullptr);
}

SutherlandHodgmanTrace trace_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                        std::span<const Vec2> convex_window) {
  SutherlandHodgmanTrace trace;
  trace.result = sutherland_hodgman(polygon, convex_window, &trace);
  return trace;
}

}  // namespace candela::raster
