// Reflection and refraction of directions at a surface, and the exact
// Fresnel reflectance of a dielectric interface for unpolarised light
// (Born & Wolf, Principles of Optics §1.5; pbrt-v4 §9.3): shared by the
// Whitted and path integrators.
//
// Consumes: unit directions and normals.
// Produces: the mirrored or refracted direction, the reflectance in [0, 1].
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec.hpp"

namespace candela::gi {

// The mirror of the incoming direction d about n (d points at the surface).
inline Vec3 reflect(Vec3 d, Vec3 n) {
  return d - n * (2.0f * dot(d, n));
}

// Snell's law: d (unit, towards the surface) through a surface whose unit
// normal n faces d's side, from index eta_i into eta_t. False on total
// internal reflection.
inline bool refract(Vec3 d, Vec3 n, float eta_ratio, Vec3& refracted) {
  const float cos_i = -dot(d, n);
  const float sin2_t = eta_ratio * eta_ratio * std::max(0.0f, 1.0f - cos_i * cos_i);
  if (sin2_t >= 1.0f) return false;
  const float cos_t = std::sqrt(1.0f - sin2_t);
  refracted = normalize(d * eta_ratio + n * (eta_ratio * cos_i - cos_t));
  return true;
}

// The Fresnel equations averaged over both polarisations; 1 beyond the
// critical angle. cos_i = cosine of the incidence angle, in [0, 1].
inline float fresnel_dielectric(float cos_i, float eta_i, float eta_t) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin_t = eta_i / eta_t * std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i));
  if (sin_t >= 1.0f) return 1.0f;
  const float cos_t = std::sqrt(std::max(0.0f, 1.0f - sin_t * sin_t));
  const float parallel = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
  const float perpendicular = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
  const float f = 0.5f * (parallel * parallel + perpendicular * perpendicular);
  return std::isfinite(f) ? std::clamp(f, 0.0f, 1.0f) : 1.0f;
}

}  // namespace candela::gi
