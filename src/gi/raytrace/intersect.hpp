// Ray–primitive intersection: the watertight ray–triangle test of Woop,
// Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013,
// and the analytic ray–sphere test (the quadratic in its numerically stable
// form, Press et al., Numerical Recipes §5.6).
//
// Consumes: a ray (ray.hpp) prepared once per ray (RayTriangleSetup), and a
//   triangle's three vertices or a sphere's centre and radius.
// Produces: whether the ray hits inside (t_min, t_max), the distance t and
//   the barycentric weights.
//
// Why watertight: the test shears and scales the triangle into the ray's
// own frame (the ray along +z through the origin), so the 2-D edge
// functions of two triangles sharing an edge are computed from the same
// values with opposite signs; a ray through a shared edge or vertex hits at
// least one of them, and no ray slips through a closed mesh. Edge values
// that come out exactly 0 in float are recomputed in double, as the paper
// prescribes. Both faces are hit (no culling).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/vec.hpp"
#include "gi/raytrace/ray.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::gi {

// The per-ray part of the watertight test: the axis the direction is
// largest along (kz) and the shear that maps the direction to +z.
struct RayTriangleSetup {
  int kx = 0, ky = 1, kz = 2;
  float shear_x = 0.0f, shear_y = 0.0f, shear_z = 1.0f;
};

inline RayTriangleSetup setup_ray_triangle(Vec3 direction) {
  RayTriangleSetup s;
  const float ax = std::abs(direction.x), ay = std::abs(direction.y), az = std::abs(direction.z);
  s.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
  s.kx = s.kz == 2 ? 0 : s.kz + 1;
  s.ky = s.kx == 2 ? 0 : s.kx + 1;
  // Keep the winding: a negative z component mirrors the frame.
  if (direction[s.kz] < 0.0f) std::swap(s.kx, s.ky);
  s.shear_x = direction[s.kx] / direction[s.kz];
  s.shear_y = direction[s.ky] / direction[s.kz];
  s.shear_z = 1.0f / direction[s.kz];
  return s;
}

namespace detail {

// The edge functions' sign test, t in (t_min, t) and the weights, in T.
template <class T>
bool finish_triangle(T u, T v, T w, T az, T bz, T cz, float t_min, float& t, float& b1, float& b2) {
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
  const T determinant = u + v + w;
  if (!(determinant != 0)) return false;  // degenerate (or NaN)
  const T scaled_t = u * az + v * bz + w * cz;
  // t = scaled_t / determinant in (t_min, t): compared before dividing,
  // with the sign of the determinant.
  if (determinant > 0) {
    if (!(scaled_t > T(t_min) * determinant && scaled_t < T(t) * determinant)) return false;
  } else if (!(scaled_t < T(t_min) * determinant && scaled_t > T(t) * determinant)) {
    return false;
  }
  const T inverse = T(1) / determinant;
  const float hit_t = static_cast<float>(scaled_t * inverse);
  if (!(hit_t > t_min && hit_t < t)) return false;
  t = hit_t;
  b1 = static_cast<float>(v * inverse);
  b2 = static_cast<float>(w * inverse);
  return true;
}

}  // namespace detail

// The triangle (a, b, c) against the ray; on a hit closer than t and
// beyond t_min, fills t and (b1, b2) (the weights of b and c) and returns true.
inline bool intersect_triangle(const RayTriangleSetup& s, Vec3 origin, float t_min, Vec3 a, Vec3 b,
                               Vec3 c, float& t, float& b1, float& b2) {
  // Plain arrays: indexing a Vec3 by a run-time axis would branch.
  const float pa[3] = {a.x - origin.x, a.y - origin.y, a.z - origin.z};
  const float pb[3] = {b.x - origin.x, b.y - origin.y, b.z - origin.z};
  const float pc[3] = {c.x - origin.x, c.y - origin.y, c.z - origin.z};
  const float ax = pa[s.kx] - s.shear_x * pa[s.kz], ay = pa[s.ky] - s.shear_y * pa[s.kz];
  const float bx = pb[s.kx] - s.shear_x * pb[s.kz], by = pb[s.ky] - s.shear_y * pb[s.kz];
  const float cx = pc[s.kx] - s.shear_x * pc[s.kz], cy = pc[s.ky] - s.shear_y * pc[s.kz];
  const float u = cx * by - cy * bx;
  const float v = ax * cy - ay * cx;
  const float w = bx * ay - by * ax;
  // The common miss, decided before anything else is computed.
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
  const float az = s.shear_z * pa[s.kz], bz = s.shear_z * pb[s.kz], cz = s.shear_z * pc[s.kz];
  // Exactly on an edge in float, or beyond float's range (vertices past
  // ~1e19): decide in double, the paper's fallback.
  if (u == 0.0f || v == 0.0f || w == 0.0f || !std::isfinite(u + v + w)) {
    const double du = static_cast<double>(cx) * by - static_cast<double>(cy) * bx;
    const double dv = static_cast<double>(ax) * cy - static_cast<double>(ay) * cx;
    const double dw = static_cast<double>(bx) * ay - static_cast<double>(by) * ax;
    return detail::finish_triangle<double>(du, dv, dw, az, bz, cz, t_min, t, b1, b2);
  }
  return detail::finish_triangle<float>(u, v, w, az, bz, cz, t_min, t, b1, b2);
}

// Four triangles side by side (structure of arrays) for the SSE version of
// the same test. Unused lanes have primitive kNoPrimitive (and copies of a
// used lane's vertices, so they compute nothing unusual).
inline constexpr int kTriangleGroupWidth = 4;

struct alignas(16) TriangleGroup {
  float a[3][4], b[3][4], c[3][4];  // [axis][lane]
  uint32_t primitive[4];
};

namespace detail {

inline Vec3 lane_vertex(const float (&v)[3][4], int lane) {
  return {v[0][lane], v[1][lane], v[2][lane]};
}

// The scalar test on lane `lane`; updates t, b1, b2 and `winner` on a hit.
inline void scalar_lane(const RayTriangleSetup& s, Vec3 origin, float t_min,
                        const TriangleGroup& group, int lane, float& t, float& b1, float& b2,
                        int& winner) {
  if (intersect_triangle(s, origin, t_min, lane_vertex(group.a, lane), lane_vertex(group.b, lane),
                         lane_vertex(group.c, lane), t, b1, b2))
    winner = lane;
}

}  // namespace detail

// The nearest of the group's triangles in (t_min, t): its lane (t, b1, b2
// filled as intersect_triangle does), or −1. Lanes whose edge values are
// exactly 0 or overflow are decided by the scalar test with its double
// fallback, so the answer is the scalar test's.
#if defined(__SSE2__)
inline int intersect_triangle_group(const RayTriangleSetup& s, Vec3 origin, float t_min,
                                    const TriangleGroup& group, float& t, float& b1, float& b2) {
  const float o[3] = {origin.x, origin.y, origin.z};
  const auto relative = [&](const float(&v)[3][4], int axis) {
    return _mm_sub_ps(_mm_load_ps(v[axis]), _mm_set1_ps(o[axis]));
  };
  const __m128 shear_x = _mm_set1_ps(s.shear_x), shear_y = _mm_set1_ps(s.shear_y);
  const __m128 shear_z = _mm_set1_ps(s.shear_z);
  const __m128 az = relative(group.a, s.kz), bz = relative(group.b, s.kz),
               cz = relative(group.c, s.kz);
  const __m128 ax = _mm_sub_ps(relative(group.a, s.kx), _mm_mul_ps(shear_x, az));
  const __m128 ay = _mm_sub_ps(relative(group.a, s.ky), _mm_mul_ps(shear_y, az));
  const __m128 bx = _mm_sub_ps(relative(group.b, s.kx), _mm_mul_ps(shear_x, bz));
  const __m128 by = _mm_sub_ps(relative(group.b, s.ky), _mm_mul_ps(shear_y, bz));
  const __m128 cx = _mm_sub_ps(relative(group.c, s.kx), _mm_mul_ps(shear_x, cz));
  const __m128 cy = _mm_sub_ps(relative(group.c, s.ky), _mm_mul_ps(shear_y, cz));
  const __m128 u = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
  const __m128 v = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
  const __m128 w = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
  const __m128 zero = _mm_setzero_ps();
  const __m128 negative =
      _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(u, zero), _mm_cmplt_ps(v, zero)), _mm_cmplt_ps(w, zero));
  const __m128 positive =
      _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(u, zero), _mm_cmpgt_ps(v, zero)), _mm_cmpgt_ps(w, zero));
  const __m128i unused = _mm_cmpeq_epi32(
      _mm_load_si128(reinterpret_cast<const __m128i*>(group.primitive)), _mm_set1_epi32(-1));
  const __m128 candidates =
      _mm_andnot_ps(_mm_or_ps(_mm_and_ps(negative, positive), _mm_castsi128_ps(unused)),
                    _mm_castsi128_ps(_mm_set1_epi32(-1)));  // neither mixed signs nor unused
  if (_mm_movemask_ps(candidates) == 0) return -1;
  const __m128 determinant = _mm_add_ps(_mm_add_ps(u, v), w);
  // Exactly zero edge values, or non-finite ones (x − x ≠ 0): the scalar
  // test with its double fallback decides those lanes.
  const __m128 finite = _mm_cmpeq_ps(_mm_sub_ps(determinant, determinant), zero);
  const __m128 exact_zero =
      _mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(u, zero), _mm_cmpeq_ps(v, zero)), _mm_cmpeq_ps(w, zero));
  const __m128 all = _mm_castsi128_ps(_mm_set1_epi32(-1));
  const __m128 slow = _mm_and_ps(candidates, _mm_or_ps(exact_zero, _mm_andnot_ps(finite, all)));
  const __m128 fast = _mm_andnot_ps(slow, candidates);
  const __m128 scaled_t = _mm_mul_ps(
      shear_z, _mm_add_ps(_mm_add_ps(_mm_mul_ps(u, az), _mm_mul_ps(v, bz)), _mm_mul_ps(w, cz)));
  // With the determinant's sign moved onto t·det: t_min·|det| < T' < t·|det|.
  const __m128 sign = _mm_and_ps(determinant, _mm_castsi128_ps(_mm_set1_epi32(INT32_MIN)));
  const __m128 abs_det = _mm_xor_ps(determinant, sign);
  const __m128 signed_t = _mm_xor_ps(scaled_t, sign);
  const __m128 in_range =
      _mm_and_ps(_mm_cmpgt_ps(signed_t, _mm_mul_ps(_mm_set1_ps(t_min), abs_det)),
                 _mm_cmplt_ps(signed_t, _mm_mul_ps(_mm_set1_ps(t), abs_det)));
  const int hits =
      _mm_movemask_ps(_mm_and_ps(_mm_and_ps(fast, in_range), _mm_cmpneq_ps(determinant, zero)));
  const int slow_lanes = _mm_movemask_ps(slow);
  int winner = -1;
  if (hits) {
    alignas(16) float t_lanes[4], v_lanes[4], w_lanes[4], d_lanes[4];
    _mm_store_ps(t_lanes, scaled_t);
    _mm_store_ps(v_lanes, v);
    _mm_store_ps(w_lanes, w);
    _mm_store_ps(d_lanes, determinant);
    for (int lane = 0; lane < 4; ++lane) {
      if (!(hits & (1 << lane))) continue;
      const float inverse = 1.0f / d_lanes[lane];
      const float hit_t = t_lanes[lane] * inverse;
      if (!(hit_t > t_min && hit_t < t)) continue;
      t = hit_t;
      b1 = v_lanes[lane] * inverse;
      b2 = w_lanes[lane] * inverse;
      winner = lane;
    }
  }
  for (int lane = 0; lane < 4; ++lane)
    if (slow_lanes & (1 << lane))
      detail::scalar_lane(s, origin, t_min, group, lane, t, b1, b2, winner);
  return winner;
}
#else
inline int intersect_triangle_group(const RayTriangleSetup& s, Vec3 origin, float t_min,
                                    const TriangleGroup& group, float& t, float& b1, float& b2) {
  int winner = -1;
  for (int lane = 0; lane < 4; ++lane)
    if (group.primitive[lane] != kNoPrimitive)
      detail::scalar_lane(s, origin, t_min, group, lane, t, b1, b2, winner);
  return winner;
}
#endif

// The sphere (centre, radius) against the ray: the nearest root in
// (t_min, t) — the far one when the near one is behind — into t.
inline bool intersect_sphere(Vec3 origin, Vec3 direction, float t_min, Vec3 center, float radius,
                             float& t) {
  // In double: a ray from far away (1e4 radii) still resolves the sphere.
  const Vec3d o = Vec3d(origin - center), d = Vec3d(direction);
  const double a = dot(d, d);
  const double half_b = dot(o, d);
  // c computed as |o − (o·d̂)d̂|² − r² would be more stable; a, c in double
  // suffice for the ranges the scenes use.
  const double c = dot(o, o) - static_cast<double>(radius) * radius;
  const double discriminant = half_b * half_b - a * c;
  if (!(discriminant >= 0.0) || !(a > 0.0)) return false;
  const double root = std::sqrt(discriminant);
  // q = −(b + sign(b)·√Δ)/2 avoids cancellation; the roots are q/a and c/q.
  const double q = half_b < 0.0 ? -half_b + root : -half_b - root;
  double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  const double candidate = t0 > t_min ? t0 : t1;
  if (!(candidate > t_min && candidate < t)) return false;
  t = static_cast<float>(candidate);
  return t > t_min && t < kInfinity;
}

}  // namespace candela::gi
