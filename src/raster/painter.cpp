#include "raster/painter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace candela::raster {
namespace {

constexpr double kEdgeOnThreshold = 1e-9;  // |c| of a unit normal below this is edge-on

bool all_finite(std::span<const Vec3> vertices) {
  return std::all_of(vertices.begin(), vertices.end(), [](Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  });
}

Contour to_contour(const DepthPolygon& polygon) {
  Contour contour;
  contour.reserve(polygon.vertices.size());
  for (Vec3 v : polygon.vertices) contour.push_back(v.xy());
  return contour;
}

struct Extents {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0, z_min = 0, z_max = 0;
};

Extents extents_of(std::span<const Vec3> vertices) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Extents e{kInf, -kInf, kInf, -kInf, kInf, -kInf};
  for (Vec3 v : vertices) {
    e.x_min = std::min<double>(e.x_min, v.x), e.x_max = std::max<double>(e.x_max, v.x);
    e.y_min = std::min<double>(e.y_min, v.y), e.y_max = std::max<double>(e.y_max, v.y);
    e.z_min = std::min<double>(e.z_min, v.z), e.z_max = std::max<double>(e.z_max, v.z);
  }
  return e;
}

// What the Newell tests need of each polygon, computed once.
struct SortInfo {
  bool drawable = false;  // finite and with at least one vertex
  Extents extents;
  std::optional<Plane> plane;
  Contour contour;
  double tolerance = 0;  // for "on the plane", relative to the coordinates' size
};

SortInfo sort_info(const DepthPolygon& polygon) {
  SortInfo info;
  info.drawable = !polygon.vertices.empty() && all_finite(polygon.vertices);
  if (!info.drawable) return info;
  info.extents = extents_of(polygon.vertices);
  info.plane = polygon_plane(polygon.vertices);
  info.contour = to_contour(polygon);
  const Extents& e = info.extents;
  const double size = std::max({std::abs(e.x_min), std::abs(e.x_max), std::abs(e.y_min),
                                std::abs(e.y_max), std::abs(e.z_min), std::abs(e.z_max)});
  info.tolerance = 1e-6 * (1.0 + size);
  return info;
}

// Every vertex behind (side > 0) or in front of (side < 0) the plane, within
// tolerance. An edge-on plane has no front or back.
bool wholly_on_side(const std::optional<Plane>& plane, std::span<const Vec3> vertices,
                    double tolerance, int side) {
  if (!plane || plane->c < kEdgeOnThreshold) return false;
  return std::all_of(vertices.begin(), vertices.end(),
                     [&](Vec3 v) { return side * plane->signed_distance(v) >= -tolerance; });
}

// Test 5, exact for the image: do the two polygons cover a common pixel
// centre inside the viewport?
bool share_pixel(const SortInfo& p, const SortInfo& q, PixelRect viewport) {
  auto to_int = [](double v, int low, int high) {
    return v <= low ? low : (v >= high ? high : static_cast<int>(v));
  };
  const Extents &a = p.extents, &b = q.extents;
  PixelRect rect;
  rect.x_begin = to_int(std::floor(std::max(a.x_min, b.x_min)), viewport.x_begin, viewport.x_end);
  rect.x_end = to_int(std::ceil(std::min(a.x_max, b.x_max)) + 1, viewport.x_begin, viewport.x_end);
  rect.y_begin = to_int(std::floor(std::max(a.y_min, b.y_min)), viewport.y_begin, viewport.y_end);
  rect.y_end = to_int(std::ceil(std::min(a.y_max, b.y_max)) + 1, viewport.y_begin, viewport.y_end);
  if (rect.empty()) return false;
  const std::vector<Span> spans_p = polygon_spans({&p.contour, 1}, FillRule::kNonZero, rect);
  const std::vector<Span> spans_q = polygon_spans({&q.contour, 1}, FillRule::kNonZero, rect);
  size_t i = 0, j = 0;
  while (i < spans_p.size() && j < spans_q.size()) {
    const Span &s = spans_p[i], &t = spans_q[j];
    if (s.y != t.y) {
      (s.y < t.y ? i : j)++;
    } else if (s.x_begin < t.x_end && t.x_begin < s.x_end) {
      return true;
    } else {
      (s.x_end < t.x_end ? i : j)++;
    }
  }
  return false;
}

// The first of Newell's tests 1-5 that shows P, drawn before Q, cannot
// wrongly cover part of Q; kNone when all fail.
NewellTest first_passing_test(const DepthPolygon& p_polygon, const SortInfo& p,
                              const DepthPolygon& q_polygon, const SortInfo& q,
                              PixelRect viewport) {
  if (!p.drawable || !q.drawable) return NewellTest::kNotDrawable;
  const Extents &a = p.extents, &b = q.extents;
  if (b.z_max <= a.z_min) return NewellTest::kDepthRangesDisjoint;  // Q wholly nearer
  if (a.x_max <= b.x_min || b.x_max <= a.x_min) return NewellTest::kXExtentsDisjoint;
  if (a.y_max <= b.y_min || b.y_max <= a.y_min) return NewellTest::kYExtentsDisjoint;
  const double tolerance = std::max(p.tolerance, q.tolerance);
  if (wholly_on_side(q.plane, p_polygon.vertices, tolerance, +1)) return NewellTest::kPBehindQPlane;
  if (wholly_on_side(p.plane, q_polygon.vertices, tolerance, -1))
    return NewellTest::kQInFrontOfPPlane;
  if (!share_pixel(p, q, viewport)) return NewellTest::kNoCommonPixel;
  return NewellTest::kNone;
}

// The swapped tests 3' and 4': Q may be drawn before P.
bool may_go_first(const DepthPolygon& q_polygon, const SortInfo& q, const DepthPolygon& p_polygon,
                  const SortInfo& p) {
  const double tolerance = std::max(p.tolerance, q.tolerance);
  return wholly_on_side(p.plane, q_polygon.vertices, tolerance, +1) ||
         wholly_on_side(q.plane, p_polygon.vertices, tolerance, -1);
}

double depth_key(const DepthPolygon& polygon, DepthSortKey key) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (polygon.vertices.empty() || !all_finite(polygon.vertices)) return kInf;
  if (key == DepthSortKey::kFarthestVertex) return extents_of(polygon.vertices).z_max;
  double sum = 0;
  for (Vec3 v : polygon.vertices) sum += v.z;
  return sum / static_cast<double>(polygon.vertices.size());
}

}  // namespace

std::optional<Plane> polygon_plane(std::span<const Vec3> vertices) {
  const size_t count = vertices.size();
  if (count < 3 || !all_finite(vertices)) return std::nullopt;
  double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
  for (size_t i = 0; i < count; ++i) {
    const Vec3d p(vertices[i]), q(vertices[(i + 1) % count]);
    nx += (p.y - q.y) * (p.z + q.z);
    ny += (p.z - q.z) * (p.x + q.x);
    nz += (p.x - q.x) * (p.y + q.y);
    cx += p.x, cy += p.y, cz += p.z;
  }
  const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(length > 0) || !std::isfinite(length)) return std::nullopt;
  const double sign = nz < 0 ? -1.0 : 1.0;  // normal towards larger z
  Plane plane{sign * nx / length, sign * ny / length, sign * nz / length, 0};
  const double n = static_cast<double>(count);
  plane.d = -(plane.a * cx / n + plane.b * cy / n + plane.c * cz / n);
  return plane;
}

std::optional<double> plane_depth_at(const Plane& plane, double x, double y) {
  if (!(plane.c >= kEdgeOnThreshold)) return std::nullopt;
  return -(plane.a * x + plane.b * y + plane.d) / plane.c;
}

std::vector<int> depth_sort_far_to_near(std::span<const DepthPolygon> polygons, DepthSortKey key) {
  std::vector<double> keys;
  keys.reserve(polygons.size());
  for (const DepthPolygon& polygon : polygons) keys.push_back(depth_key(polygon, key));
  std::vector<int> order(polygons.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&keys](int a, int b) {
    return keys[static_cast<size_t>(a)] > keys[static_cast<size_t>(b)];
  });
  return order;
}

namespace {

// The Newell loop, shared by the fast and the traced entry points.
NewellSortResult sort_newell(std::span<const DepthPolygon> polygons, PixelRect viewport,
                             bool record_steps) {
  std::vector<SortInfo> info;
  info.reserve(polygons.size());
  for (const DepthPolygon& polygon : polygons) info.push_back(sort_info(polygon));
  NewellSortResult result;
  auto record = [&](NewellStep step) {
    if (record_steps) result.steps.push_back(step);
  };
  std::vector<int> pending = depth_sort_far_to_near(polygons, DepthSortKey::kFarthestVertex);
  std::vector<uint8_t> moved(polygons.size(), 0);
  auto at = [](auto& v, int i) -> auto& {
    return v[static_cast<size_t>(i)];
  };
  size_t head = 0;
  while (head < pending.size()) {
    const int p = pending[head];
    std::vector<OrderingConflict> conflicts;
    bool restarted = false;
    for (size_t k = head + 1; k < pending.size() && !restarted; ++k) {
      const int q = pending[k];
      const NewellTest test =
          first_passing_test(at(polygons, p), at(info, p), at(polygons, q), at(info, q), viewport);
      if (test != NewellTest::kNone) {
        record({NewellAction::kPassed, p, q, test});
      } else if (!may_go_first(at(polygons, q), at(info, q), at(polygons, p), at(info, p))) {
        record({NewellAction::kStraddle, p, q, test});
        conflicts.push_back({OrderingProblem::kStraddle, {p, q}});
      } else if (at(moved, q)) {
        // Q already had to move to the front once: the polygons that moved
        // ahead of it since obscure each other in a cycle.
        record({NewellAction::kCycle, p, q, test});
        OrderingConflict cycle{OrderingProblem::kCycle, {p}};
        for (size_t m = head + 1; m < k; ++m)
          if (at(moved, pending[m])) cycle.polygons.push_back(pending[m]);
        cycle.polygons.push_back(q);
        conflicts.push_back(std::move(cycle));
      } else {
        record({NewellAction::kMovedQ, p, q, test});
        at(moved, q) = 1;
        std::rotate(pending.begin() + static_cast<std::ptrdiff_t>(head),
                    pending.begin() + static_cast<std::ptrdiff_t>(k),
                    pending.begin() + static_cast<std::ptrdiff_t>(k + 1));
        ++result.moves;
        restarted = true;
      }
    }
    if (restarted) continue;
    record({NewellAction::kDrawn, p, -1, NewellTest::kNone});
    result.conflicts.insert(result.conflicts.end(), conflicts.begin(), conflicts.end());
    result.order.push_back(p);
    ++head;
  }
  return result;
}

}  // namespace

NewellSortResult depth_sort_newell(std::span<const DepthPolygon> polygons, PixelRect viewport) {
  return sort_newell(polygons, viewport, false);
}

NewellSortResult trace_depth_sort_newell(std::span<const DepthPolygon> polygons,
                                         PixelRect viewport) {
  return sort_newell(polygons, viewport, true);
}

void draw_polygons_in_order(ImageRgba8& image, std::span<const DepthPolygon> polygons,
                            std::span<const int> order) {
  const PixelRect rect{0, 0, image.width(), image.height()};
  for (int index : order) {
    if (index < 0 || static_cast<size_t>(index) >= polygons.size()) continue;
    const DepthPolygon& polygon = polygons[static_cast<size_t>(index)];
    const Contour contour = to_contour(polygon);
    fill_polygon(std::span<const Vec2>(contour), FillRule::kNonZero, rect,
                 [&](int y, int x_begin, int x_end) {
                   Rgba8* row = image.row(y);
                   std::fill(row + x_begin, row + x_end, polygon.color);
                 });
  }
}

void draw_polygons_depth_buffered(ImageRgba8& image, DepthBuffer& depth,
                                  std::span<const DepthPolygon> polygons, DepthState state) {
  const PixelRect rect{0, 0, std::min(image.width(), depth.width()),
                       std::min(image.height(), depth.height())};
  for (const DepthPolygon& polygon : polygons) {
    const std::optional<Plane> plane = polygon_plane(polygon.vertices);
    if (!plane) continue;  // degenerate or non-finite: covers no pixel centre
    // Edge-on polygons have no depth per pixel; their mean depth stands in.
    const double mean_depth = depth_key(polygon, DepthSortKey::kCentroid);
    const Contour contour = to_contour(polygon);
    fill_polygon(std::span<const Vec2>(contour), FillRule::kNonZero, rect,
                 [&](int y, int x_begin, int x_end) {
                   for (int x = x_begin; x < x_end; ++x) {
                     const double z = plane_depth_at(*plane, x + 0.5, y + 0.5).value_or(mean_depth);
                     if (depth_test_and_write(depth, x, y, static_cast<float>(z), state))
                       image.at(x, y) = polygon.color;
                   }
                 });
  }
}

}  // namespace candela::raster
