#include "gi/radiosity/form_factor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "gi/raytrace/ray.hpp"

namespace candela::gi::radiosity {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

float point_to_polygon_form_factor(Vec3 point, Vec3 normal, std::span<const Vec3> polygon) {
  if (polygon.size() < 3 || !is_finite(point) || !is_finite(normal)) return 0.0f;
  for (const Vec3& v : polygon)
    if (!is_finite(v)) return 0.0f;
  const Vec3d p(point), n(normalize(Vec3d(normal)));
  double sum = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Vec3d r0 = normalize(Vec3d(polygon[k]) - p);
    const Vec3d r1 = normalize(Vec3d(polygon[(k + 1) % polygon.size()]) - p);
    const Vec3d c = cross(r0, r1);
    const double sine = length(c);
    if (!(sine > 1e-15)) continue;  // the edge points through the point: no contribution
    const double gamma = std::atan2(sine, std::clamp(dot(r0, r1), -1.0, 1.0));
    sum += gamma * dot(n, c) / sine;
  }
  const double f = std::abs(sum) / (2.0 * kPi);
  return std::isfinite(f) ? static_cast<float>(std::min(f, 1.0)) : 0.0f;
}

Vec3 triangle_point(const SourceTriangle& t, float u, float v) {
  const float s = std::sqrt(u);
  return t.a * (1.0f - s) + t.b * (s * (1.0f - v)) + t.c * (s * v);
}

std::vector<Vec3> clip_to_hemisphere(std::span<const Vec3> polygon, Vec3 point, Vec3 normal) {
  std::vector<Vec3> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Vec3 a = polygon[k], b = polygon[(k + 1) % polygon.size()];
    const float da = dot(a - point, normal), db = dot(b - point, normal);
    if (da >= 0.0f) out.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

float ray_cast_form_factor(const Accel* accel, Vec3 point, Vec3 normal,
                           const SourceTriangle& source, int samples, float offset,
                           float factor_per_sample) {
  const Vec3 twice = cross(source.b - source.a, source.c - source.a);
  const float twice_area = length(twice);
  if (!(twice_area > 0.0f) || !std::isfinite(twice_area) || !is_finite(point) || !is_finite(normal))
    return 0.0f;
  const Vec3 source_normal = twice / twice_area;
  // Only the front emits: a receiver behind the source's plane sees nothing.
  if (dot(point - source.a, source_normal) <= 0.0f) return 0.0f;
  const std::array<Vec3, 3> corners{source.a, source.b, source.c};
  const std::vector<Vec3> visible_part = clip_to_hemisphere(corners, point, normal);
  const float unoccluded = point_to_polygon_form_factor(point, normal, visible_part);
  if (accel == nullptr || !(unoccluded > 0.0f)) return unoccluded;
  int wanted = std::max(samples, 1);
  if (factor_per_sample > 0.0f)
    wanted = std::min(wanted, static_cast<int>(std::ceil(unoccluded / factor_per_sample)));
  const int grid = std::max(1, static_cast<int>(std::ceil(std::sqrt(std::max(wanted, 1)))));
  const float piece = 0.5f * twice_area / static_cast<float>(grid * grid);
  const Vec3 origin = point + normal * offset;
  double visible = 0.0, total = 0.0;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      // Cell centres: deterministic, so a solution does not depend on a seed.
      const Vec3 y = triangle_point(source, (static_cast<float>(i) + 0.5f) / grid,
                                    (static_cast<float>(j) + 0.5f) / grid);
      const Vec3 d = y - point;
      const float r2 = dot(d, d);
      if (!(r2 > 0.0f)) continue;
      const float r = std::sqrt(r2);
      const float cos_receiver = dot(normal, d) / r;
      const float cos_source = -dot(source_normal, d) / r;
      if (cos_receiver <= 0.0f || cos_source <= 0.0f) continue;
      const double weight = static_cast<double>(cos_receiver * cos_source * piece) /
                            (kPi * static_cast<double>(r2) + static_cast<double>(piece));
      total += weight;
      Ray ray{origin, y + source_normal * offset - origin, 0.0f, 1.0f - 1e-4f};
      if (!accel->occluded(ray)) visible += weight;
    }
  if (!(total > 0.0)) return unoccluded;
  return static_cast<float>(static_cast<double>(unoccluded) * visible / total);
}

}  // namespace candela::gi::radiosity
