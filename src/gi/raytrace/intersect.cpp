#include "gi/raytrace/intersect.hpp"

#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::gi {
namespace {

Vec3 lane_vertex(const float (&v)[3][4], int lane) {
  return {v[0][lane], v[1][lane], v[2][lane]};
}

// The scalar test on lane `lane`; updates t, b1, b2 and `winner` on a hit.
void scalar_lane(const RayTriangleSetup& s, Vec3 origin, float t_min, const TriangleGroup& group,
                 int lane, float& t, float& b1, float& b2, int& winner) {
  if (intersect_triangle(s, origin, t_min, lane_vertex(group.a, lane), lane_vertex(group.b, lane),
                         lane_vertex(group.c, lane), t, b1, b2))
    winner = lane;
}

}  // namespace

#if defined(__SSE2__)
int intersect_triangle_group(const RayTriangleSetup& s, Vec3 origin, float t_min,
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
    if (slow_lanes & (1 << lane)) scalar_lane(s, origin, t_min, group, lane, t, b1, b2, winner);
  return winner;
}
#else
int intersect_triangle_group(const RayTriangleSetup& s, Vec3 origin, float t_min,
                             const TriangleGroup& group, float& t, float& b1, float& b2) {
  int winner = -1;
  for (int lane = 0; lane < 4; ++lane)
    if (group.primitive[lane] != kNoPrimitive)
      scalar_lane(s, origin, t_min, group, lane, t, b1, b2, winner);
  return winner;
}
#endif

}  // namespace candela::gi
