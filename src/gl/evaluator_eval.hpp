// Bézier evaluation for the GL evaluators (spec 1.5 §5.1): the curve
// p(u) = Σ_{i=0..n} B_i^n(u) R_i and the surface
// p(u, v) = Σ_i Σ_j B_i^n(u) B_j^m(v) R_ij, with B_i^n the Bernstein
// polynomials, by de Casteljau's repeated linear interpolation (numerically
// stable for every order up to GL_MAX_EVAL_ORDER; no binomial coefficients).
//
// Consumes: control points as a flat array of `components` floats each
// (1 … 4), packed: a curve's point i at i·components; a surface's point
// (i, j) — i along u, j along v — at (i·vorder + j)·components (the layout
// glGetMap(GL_COEFF) returns); the parameter already mapped to [0, 1]
// ((u − u1)/(u2 − u1)), though any value extrapolates.
// Produces: the point and, on request, its partial derivatives with respect
// to those normalized parameters (for GL_AUTO_NORMAL).
// Pure functions: no GL state, no allocation.
#pragma once

#include <span>

namespace candela::gl {

inline constexpr int kMaxEvaluatorComponents = 4;
inline constexpr int kMaxEvaluatorOrder = 30;  // = GL_MAX_EVAL_ORDER (gl/limits.hpp)

// The curve of `order` (1 … kMaxEvaluatorOrder) points at t: writes
// `components` values to `point` and, if `derivative` is not null, dp/dt.
void evaluate_bezier_curve(std::span<const float> points, int order, int components, float t,
                           float* point, float* derivative = nullptr);

// The surface of uorder × vorder points at (u, v): writes `point` and, if
// both are not null, ∂p/∂u and ∂p/∂v.
void evaluate_bezier_surface(std::span<const float> points, int uorder, int vorder, int components,
                             float u, float v, float* point, float* du = nullptr,
                             float* dv = nullptr);

}  // namespace candela::gl
