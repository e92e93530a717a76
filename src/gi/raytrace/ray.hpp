// Rays and ray hits: the values every part of the ray tracer passes around.
//
// Consumes: nothing (plain data).
// Produces: the input of the intersection routines (intersect.hpp, bvh.hpp,
//   accel.hpp) and the integrators.
//
// Contract: a ray is the half-open segment origin + t·direction for t in
// (t_min, t_max). The direction need not be unit length (instances transform
// it into object space unnormalised, so t means the same everywhere). A ray
// with a non-finite origin or direction hits nothing (accel.hpp checks).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/vec.hpp"

namespace candela::gi {

inline constexpr float kInfinity = std::numeric_limits<float>::infinity();
inline constexpr uint32_t kNoPrimitive = 0xffffffffu;

struct Ray {
  Vec3 origin;
  Vec3 direction;
  float t_min = 0.0f;
  float t_max = kInfinity;
};

// The nearest hit found so far. For a triangle (b1, b2) are the barycentric
// weights of its second and third vertices; for a sphere they are unused.
struct Hit {
  float t = kInfinity;
  float b1 = 0.0f, b2 = 0.0f;
  uint32_t instance = kNoPrimitive;
  uint32_t primitive = kNoPrimitive;
  bool found() const { return primitive != kNoPrimitive; }
};

inline bool is_finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

inline bool is_valid_ray(const Ray& ray) {
  return is_finite(ray.origin) && is_finite(ray.direction) &&
         (ray.direction.x != 0.0f || ray.direction.y != 0.0f || ray.direction.z != 0.0f) &&
         !std::isnan(ray.t_min) && !std::isnan(ray.t_max);
}

}  // namespace candela::gi
