#include "gl/evaluator_eval.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

namespace candela::gl {
namespace {

using Scratch = std::array<float, kMaxEvaluatorOrder * kMaxEvaluatorComponents>;

// De Casteljau over `order` points `stride` floats apart: after order − 2
// rounds of lerps two points P0, P1 remain; p(t) = (1 − t)·P0 + t·P1 and
// dp/dt = n·(P1 − P0) with n = order − 1 (the degree).
void de_casteljau(const float* points, size_t stride, int order, int components, float t,
                  float* point, float* derivative) {
  const size_t k = static_cast<size_t>(components);
  if (order == 1) {
    std::copy_n(points, k, point);
    if (derivative) std::fill_n(derivative, k, 0.0f);
    return;
  }
  Scratch level{};
  for (size_t i = 0; i < static_cast<size_t>(order); ++i)
    std::copy_n(points + i * stride, k, level.data() + i * k);
  const float s = 1.0f - t;
  for (int remaining = order - 1; remaining > 1; --remaining)
    for (size_t i = 0; i < static_cast<size_t>(remaining); ++i)
      for (size_t c = 0; c < k; ++c)
        level[i * k + c] = s * level[i * k + c] + t * level[(i + 1) * k + c];
  const float degree = static_cast<float>(order - 1);
  for (size_t c = 0; c < k; ++c) {
    point[c] = s * level[c] + t * level[k + c];
    if (derivative) derivative[c] = degree * (level[k + c] - level[c]);
  }
}

}  // namespace

void evaluate_bezier_curve(std::span<const float> points, int order, int components, float t,
                           float* point, float* derivative) {
  de_casteljau(points.data(), static_cast<size_t>(components), order, components, t, point,
               derivative);
}

// p(u, v) = Σ_i B_i(u) C_i(v) with the v-curves C_i(v) = Σ_j B_j(v) R_ij:
// ∂p/∂u is the u-curve's derivative over the C_i, ∂p/∂v the u-curve over
// the C_i'.
void evaluate_bezier_surface(std::span<const float> points, int uorder, int vorder, int components,
                             float u, float v, float* point, float* du, float* dv) {
  const size_t k = static_cast<size_t>(components);
  const bool derivatives = du != nullptr && dv != nullptr;
  Scratch curves{}, curve_derivatives{};
  for (size_t i = 0; i < static_cast<size_t>(uorder); ++i)
    de_casteljau(points.data() + i * static_cast<size_t>(vorder) * k, k, vorder, components, v,
                 curves.data() + i * k, derivatives ? curve_derivatives.data() + i * k : nullptr);
  de_casteljau(curves.data(), k, uorder, components, u, point, derivatives ? du : nullptr);
  if (derivatives) de_casteljau(curve_derivatives.data(), k, uorder, components, u, dv, nullptr);
}

}  // namespace candela::gl
