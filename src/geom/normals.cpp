#include "geom/normals.hpp"

#include <algorithm>
#include <cmath>

namespace candela::geom {
namespace {

// a × b after scaling both edges by their largest component, so that huge
// finite coordinates do not overflow the products (the direction is unchanged).
Vec3 scaled_cross(Vec3 a, Vec3 b) {
  const float scale = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(a.z), std::fabs(b.x),
                                std::fabs(b.y), std::fabs(b.z)});
  if (!(scale > 0.0f) || !std::isfinite(scale)) return {};
  return cross(a / scale, b / scale);
}

}  // namespace

Vec3 triangle_normal_clockwise(Vec3 p0, Vec3 p1, Vec3 p2) {
  return normalize_or_zero(scaled_cross(p2 - p0, p1 - p0));
}

Vec3 triangle_normal_counter_clockwise(Vec3 p0, Vec3 p1, Vec3 p2) {
  return normalize_or_zero(scaled_cross(p1 - p0, p2 - p0));
}

}  // namespace candela::geom
