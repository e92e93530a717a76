// Surface normals three ways (Angel, "Interactive Computer Graphics", §6.3
// "Computation of vectors": normal from three points, from an implicit
// surface, from a parametric surface), with the unit-sphere examples.
//
// Consumes: points, or a surface as a callable (implicit f(p) and its
//   gradient; parametric p(u, v) and its partial derivatives).
// Produces: unit normals, or the ZERO vector when the input defines none
//   (collinear or coincident points, zero gradient, a singular
//   parametrisation such as the sphere's poles, non-finite input): never NaN.
//
// Orientation:
// - triangle_normal_clockwise(p0, p1, p2) = (p2 − p0) × (p1 − p0), normalised:
//   the order the issue writes. It points towards a viewer who sees p0, p1,
//   p2 CLOCKWISE (it is the back side's normal of a counter-clockwise
//   triangle).
// - triangle_normal_counter_clockwise(p0, p1, p2) = (p1 − p0) × (p2 − p0):
//   points towards a viewer who sees the points counter-clockwise. This is
//   the convention of geom::Mesh and OpenGL's default glFrontFace(GL_CCW).
// - implicit_normal: the gradient points towards increasing f, i.e. outwards
//   for f < 0 inside (the sphere f = p·p − 1).
// - parametric_normal(∂p/∂u, ∂p/∂v) = ∂p/∂u × ∂p/∂v. For the sphere
//   p(u, v) = (cos u sin v, sin u sin v, cos v) (u the azimuth, v the polar
//   angle from +z) that is INWARD (−p); swap the arguments for outward.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec.hpp"

namespace candela::geom {

// v / |v|, or the zero vector when |v| is zero or not finite.
inline Vec3 normalize_or_zero(Vec3 v) {
  // Scale by the largest component first so that huge (1e30) finite vectors
  // do not overflow in the squared length.
  const float scale = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (!(scale > 0.0f) || !std::isfinite(scale)) return {};
  const Vec3 scaled = v / scale;
  return scaled / length(scaled);
}

// Unit normal of the triangle; see the orientation notes above.
Vec3 triangle_normal_clockwise(Vec3 p0, Vec3 p1, Vec3 p2);
Vec3 triangle_normal_counter_clockwise(Vec3 p0, Vec3 p1, Vec3 p2);

// Normal of the implicit surface f(p) = 0 at p from its analytic gradient.
template <class Gradient>
Vec3 implicit_normal(Gradient&& gradient, Vec3 p) {
  return normalize_or_zero(gradient(p));
}

// The gradient of f by central differences, (f(p + h e_i) − f(p − h e_i)) / 2h:
// error O(h²) for smooth f, plus rounding of order eps·|f| / h.
template <class Function>
Vec3 numerical_gradient(Function&& f, Vec3 p, float step = 1e-3f) {
  Vec3 gradient;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 forward = p, backward = p;
    forward[axis] += step;
    backward[axis] -= step;
    gradient[axis] = (f(forward) - f(backward)) / (2.0f * step);
  }
  return gradient;
}

template <class Function>
Vec3 implicit_normal_numerical(Function&& f, Vec3 p, float step = 1e-3f) {
  return normalize_or_zero(numerical_gradient(f, p, step));
}

// Normal of a parametric surface from its partial derivatives at a point.
inline Vec3 parametric_normal(Vec3 dp_du, Vec3 dp_dv) {
  return normalize_or_zero(cross(normalize_or_zero(dp_du), normalize_or_zero(dp_dv)));
}

// The partial derivatives by central differences, then parametric_normal.
template <class Surface>
Vec3 parametric_normal_numerical(Surface&& surface, float u, float v, float step = 1e-3f) {
  const Vec3 dp_du = (surface(u + step, v) - surface(u - step, v)) / (2.0f * step);
  const Vec3 dp_dv = (surface(u, v + step) - surface(u, v - step)) / (2.0f * step);
  return parametric_normal(dp_du, dp_dv);
}

// The unit sphere as an implicit surface, f(p) = p·p − 1, ∇f = 2p.
inline float unit_sphere_implicit(Vec3 p) {
  return dot(p, p) - 1.0f;
}
inline Vec3 unit_sphere_gradient(Vec3 p) {
  return p * 2.0f;
}

// The unit sphere as a parametric surface (u azimuth, v polar angle).
inline Vec3 unit_sphere_point(float u, float v) {
  return {std::cos(u) * std::sin(v), std::sin(u) * std::sin(v), std::cos(v)};
}
inline Vec3 unit_sphere_du(float u, float v) {
  return {-std::sin(u) * std::sin(v), std::cos(u) * std::sin(v), 0.0f};
}
inline Vec3 unit_sphere_dv(float u, float v) {
  return {std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), -std::sin(v)};
}

}  // namespace candela::geom
