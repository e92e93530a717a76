// The de Casteljau evaluation of gl/evaluator_eval.hpp against the spec's
// formula itself (§5.1): the Bernstein sum Σ C(n, i) t^i (1 − t)^(n−i) R_i,
// computed in double, and its derivative n Σ B_i^(n−1)(t) (R_(i+1) − R_i).
#include "gl/evaluator_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace candela::gl {
namespace {

double binomial(int n, int k) {
  double result = 1;
  for (double i = 1; i <= k; ++i) result = result * (n - k + i) / i;
  return result;
}

// B_i^n(t), the i-th Bernstein polynomial of degree n.
double bernstein(int n, int i, double t) {
  if (i < 0 || i > n) return 0;
  return binomial(n, i) * std::pow(t, i) * std::pow(1 - t, n - i);
}

// dB_i^n/dt = n (B_(i−1)^(n−1) − B_i^(n−1)).
double bernstein_derivative(int n, int i, double t) {
  if (n == 0) return 0;
  return n * (bernstein(n - 1, i - 1, t) - bernstein(n - 1, i, t));
}

std::vector<float> random_points(std::mt19937& random, size_t count) {
  std::uniform_real_distribution<float> coordinate(-1, 1);
  std::vector<float> points(count);
  for (float& p : points) p = coordinate(random);
  return points;
}

// Values of magnitude ≤ 1 summed by order-many float lerps (value), or
// scaled by the degree (derivatives).
double tolerance(int order) {
  return 4e-6 * order;
}

TEST(EvaluatorEval, CurveMatchesTheBernsteinSumForEveryOrderAndWidth) {
  std::mt19937 random(5);
  for (int order = 1; order <= kMaxEvaluatorOrder; ++order)
    for (int k = 1; k <= 4; ++k) {
      const std::vector<float> points = random_points(random, static_cast<size_t>(order * k));
      for (float t : {0.0f, 1.0f, 0.5f, 0.123f, 0.77f, -0.25f, 1.3f}) {
        float point[4], derivative[4];
        evaluate_bezier_curve(points, order, k, t, point, derivative);
        for (int c = 0; c < k; ++c) {
          double sum = 0, slope = 0;
          for (int i = 0; i < order; ++i) {
            const double r = points[static_cast<size_t>(i * k + c)];
            sum += bernstein(order - 1, i, t) * r;
            slope += bernstein_derivative(order - 1, i, t) * r;
          }
          // Outside [0, 1] the polynomial grows like 1.3^n: scale the bound.
          const double scale =
              std::pow(std::max(1.0, std::abs(double{t}) + std::abs(1.0 - t)), order);
          EXPECT_NEAR(point[c], sum, tolerance(order) * scale)
              << "order " << order << " k " << k << " t " << t;
          EXPECT_NEAR(derivative[c], slope, tolerance(order) * order * scale)
              << "order " << order << " k " << k << " t " << t;
        }
      }
    }
}

TEST(EvaluatorEval, CurveInterpolatesItsEndPoints) {
  const std::vector<float> points{1, 2, 5, -3, 7, 9};  // 3 points, k = 2
  float point[2];
  evaluate_bezier_curve(points, 3, 2, 0.0f, point);
  EXPECT_EQ(point[0], 1);
  EXPECT_EQ(point[1], 2);
  evaluate_bezier_curve(points, 3, 2, 1.0f, point);
  EXPECT_EQ(point[0], 7);
  EXPECT_EQ(point[1], 9);
}

TEST(EvaluatorEval, SurfaceMatchesTheBernsteinSumWithUAndVDistinct) {
  std::mt19937 random(11);
  const int orders[][2] = {{1, 1}, {1, 4}, {4, 1}, {2, 3}, {3, 5}, {4, 4}, {7, 2}, {30, 30}};
  for (const auto& order : orders) {
    const int uorder = order[0], vorder = order[1];
    for (int k = 1; k <= 4; ++k) {
      const std::vector<float> points =
          random_points(random, static_cast<size_t>(uorder * vorder * k));
      for (auto [u, v] : {std::pair{0.2f, 0.7f}, {0.9f, 0.1f}, {0.0f, 1.0f}, {0.5f, 0.5f}}) {
        float point[4], du[4], dv[4];
        evaluate_bezier_surface(points, uorder, vorder, k, u, v, point, du, dv);
        for (int c = 0; c < k; ++c) {
          double sum = 0, sum_u = 0, sum_v = 0;
          for (int i = 0; i < uorder; ++i)
            for (int j = 0; j < vorder; ++j) {
              const double r = points[static_cast<size_t>((i * vorder + j) * k + c)];
              const double bu = bernstein(uorder - 1, i, u), bv = bernstein(vorder - 1, j, v);
              sum += bu * bv * r;
              sum_u += bernstein_derivative(uorder - 1, i, u) * bv * r;
              sum_v += bu * bernstein_derivative(vorder - 1, j, v) * r;
            }
          const double bound = tolerance(uorder + vorder);
          EXPECT_NEAR(point[c], sum, bound) << uorder << "x" << vorder << " k " << k;
          EXPECT_NEAR(du[c], sum_u, bound * uorder) << uorder << "x" << vorder << " k " << k;
          EXPECT_NEAR(dv[c], sum_v, bound * vorder) << uorder << "x" << vorder << " k " << k;
        }
      }
    }
  }
}

TEST(EvaluatorEval, SurfaceWithoutDerivativesGivesTheSamePoint) {
  std::mt19937 random(3);
  const std::vector<float> points = random_points(random, 3 * 4 * 3);
  float with[3], without[3], du[3], dv[3];
  evaluate_bezier_surface(points, 3, 4, 3, 0.3f, 0.6f, with, du, dv);
  evaluate_bezier_surface(points, 3, 4, 3, 0.3f, 0.6f, without);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(with[c], without[c]);
}

}  // namespace
}  // namespace candela::gl
