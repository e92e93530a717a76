// Normals from three points, implicit and parametric surfaces, against the
// analytic normals of a plane, the unit sphere, an ellipsoid and a torus.
#include "geom/normals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace candela::geom {
namespace {

void expect_vec(Vec3 actual, Vec3 expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

constexpr Vec3 kZero{0.0f, 0.0f, 0.0f};
constexpr float kPi = std::numbers::pi_v<float>;

TEST(TriangleNormal, OrientationOfBothConventions) {
  // Seen from +z, (0,0,0) → (1,0,0) → (0,1,0) turns counter-clockwise.
  const Vec3 p0{0, 0, 0}, p1{1, 0, 0}, p2{0, 1, 0};
  expect_vec(triangle_normal_counter_clockwise(p0, p1, p2), {0, 0, 1});
  // The order (p2 − p0) × (p1 − p0) gives the opposite side.
  expect_vec(triangle_normal_clockwise(p0, p1, p2), {0, 0, -1});
  expect_vec(triangle_normal_clockwise(p0, p2, p1), {0, 0, 1});
}

TEST(TriangleNormal, PlaneThroughThreePoints) {
  // 2x + 3y + 6z = 6 meets the axes at (3,0,0), (0,2,0), (0,0,1): normal (2,3,6)/7.
  const Vec3 n = triangle_normal_counter_clockwise({3, 0, 0}, {0, 2, 0}, {0, 0, 1});
  expect_vec(n, {2.0f / 7.0f, 3.0f / 7.0f, 6.0f / 7.0f});
  // The implicit plane f = 2x + 3y + 6z − 6 agrees, analytically and numerically.
  const auto plane = [](Vec3 p) { return 2 * p.x + 3 * p.y + 6 * p.z - 6; };
  expect_vec(implicit_normal([](Vec3) { return Vec3{2, 3, 6}; }, {1, 1, 1}), n);
  expect_vec(implicit_normal_numerical(plane, {1, 1, 1}), n, 1e-4f);
}

TEST(TriangleNormal, DegenerateInputGivesTheZeroVector) {
  expect_vec(triangle_normal_counter_clockwise({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), kZero);
  expect_vec(triangle_normal_clockwise({1, 2, 3}, {1, 2, 3}, {1, 2, 3}), kZero);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expect_vec(triangle_normal_counter_clockwise({nan, 0, 0}, {1, 0, 0}, {0, 1, 0}), kZero, 0.0f);
  expect_vec(triangle_normal_counter_clockwise({inf, 0, 0}, {1, 0, 0}, {0, 1, 0}), kZero, 0.0f);
  expect_vec(normalize_or_zero({nan, 1, 1}), kZero, 0.0f);
}

TEST(TriangleNormal, HugeCoordinatesDoNotOverflow) {
  const float big = 1e30f;
  expect_vec(triangle_normal_counter_clockwise({0, 0, big}, {big, 0, big}, {0, big, big}),
             {0, 0, 1});
  expect_vec(normalize_or_zero({3e30f, 0, 4e30f}), {0.6f, 0, 0.8f});
  expect_vec(normalize_or_zero({3e-30f, 0, 4e-30f}), {0.6f, 0, 0.8f});
}

// Points on the unit sphere at random (u, v), fixed seed.
std::vector<std::pair<float, float>> random_angles(int count) {
  std::mt19937 rng(20240604);
  std::uniform_real_distribution<float> azimuth(0.0f, 2.0f * kPi), polar(0.05f, kPi - 0.05f);
  std::vector<std::pair<float, float>> angles;
  angles.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) angles.emplace_back(azimuth(rng), polar(rng));
  return angles;
}

TEST(ImplicitNormal, UnitSphereGradientIsThePoint) {
  for (auto [u, v] : random_angles(200)) {
    const Vec3 p = unit_sphere_point(u, v);
    expect_vec(implicit_normal(unit_sphere_gradient, p), p);
    expect_vec(implicit_normal_numerical(unit_sphere_implicit, p), p, 1e-4f);
    expect_vec(implicit_normal(unit_sphere_gradient, p * 3.0f), p);  // off the surface too
  }
}

TEST(ImplicitNormal, ZeroGradientGivesTheZeroVector) {
  expect_vec(implicit_normal(unit_sphere_gradient, kZero), kZero, 0.0f);
  expect_vec(implicit_normal_numerical(unit_sphere_implicit, kZero), kZero, 0.0f);
  expect_vec(implicit_normal_numerical([](Vec3) { return 5.0f; }, {1, 2, 3}), kZero, 0.0f);
}

TEST(ImplicitNormal, EllipsoidNumericalMatchesAnalytic) {
  // x²/1 + y²/4 + z²/9 = 1: ∇f ∝ (x, y/4, z/9).
  const auto ellipsoid = [](Vec3 p) { return p.x * p.x + p.y * p.y / 4 + p.z * p.z / 9 - 1; };
  for (auto [u, v] : random_angles(200)) {
    const Vec3 s = unit_sphere_point(u, v);
    const Vec3 p{s.x, 2 * s.y, 3 * s.z};
    const Vec3 analytic = normalize(Vec3{p.x, p.y / 4, p.z / 9});
    expect_vec(implicit_normal_numerical(ellipsoid, p), analytic, 2e-4f);
    EXPECT_GT(dot(analytic, p), 0.0f);  // outward
  }
}

TEST(ParametricNormal, UnitSphereCrossProductIsInward) {
  for (auto [u, v] : random_angles(200)) {
    const Vec3 p = unit_sphere_point(u, v);
    // ∂p/∂u × ∂p/∂v = −sin v · p for this parametrisation: inward.
    expect_vec(parametric_normal(unit_sphere_du(u, v), unit_sphere_dv(u, v)), -p);
    expect_vec(parametric_normal(unit_sphere_dv(u, v), unit_sphere_du(u, v)), p);
    expect_vec(parametric_normal_numerical(unit_sphere_point, u, v), -p, 1e-3f);
  }
}

TEST(ParametricNormal, SingularPoleGivesTheZeroVector) {
  // At v = 0 every u gives the same point: ∂p/∂u = 0.
  expect_vec(parametric_normal(unit_sphere_du(1.0f, 0.0f), unit_sphere_dv(1.0f, 0.0f)), kZero,
             0.0f);
  expect_vec(parametric_normal_numerical(unit_sphere_point, 1.0f, 0.0f), kZero, 0.0f);
}

TEST(Normals, TorusImplicitAndParametricAgreeWithAnalytic) {
  constexpr float kMajor = 2.0f, kMinor = 0.5f;
  const auto torus_point = [](float u, float v) {
    const float ring = kMajor + kMinor * std::cos(v);
    return Vec3{ring * std::cos(u), ring * std::sin(u), kMinor * std::sin(v)};
  };
  const auto torus_implicit = [](Vec3 p) {
    const float ring = std::sqrt(p.x * p.x + p.y * p.y) - kMajor;
    return ring * ring + p.z * p.z - kMinor * kMinor;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> angle(0.0f, 2.0f * kPi);
  for (int i = 0; i < 200; ++i) {
    const float u = angle(rng), v = angle(rng);
    // The outward normal: (cos u cos v, sin u cos v, sin v).
    const Vec3 analytic{std::cos(u) * std::cos(v), std::sin(u) * std::cos(v), std::sin(v)};
    expect_vec(parametric_normal_numerical(torus_point, u, v), analytic, 1e-3f);
    expect_vec(implicit_normal_numerical(torus_implicit, torus_point(u, v)), analytic, 1e-3f);
  }
}

}  // namespace
}  // namespace candela::geom
