// Form factors against the analytic formulas (Howell, "A Catalog of
// Radiation Heat Transfer Configuration Factors": parallel and perpendicular
// rectangles, a differential area to a coaxial disk), and the hemicube
// against the ray-cast estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gi/radiosity/form_factor.hpp"
#include "gi/radiosity/hemicube.hpp"
#include "gi/radiosity_worlds.hpp"

namespace candela::gi::radiosity {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Two coaxial parallel rectangles a × b at distance c (Howell C-11).
double parallel_rectangles(double a, double b, double c) {
  const double x = a / c, y = b / c;
  const double x1 = std::sqrt(1 + x * x), y1 = std::sqrt(1 + y * y);
  return 2.0 / (kPi * x * y) *
         (std::log(x1 * y1 / std::sqrt(1 + x * x + y * y)) + x * y1 * std::atan(x / y1) +
          y * x1 * std::atan(y / x1) - x * std::atan(x) - y * std::atan(y));
}

// From a w × h rectangle to a w × l one sharing its edge w at 90° (Howell C-14).
double perpendicular_rectangles(double w, double h, double l) {
  const double hh = h / w, ll = l / w, h2 = hh * hh, l2 = ll * ll, s = std::sqrt(h2 + l2);
  const double log_term = std::log((1 + l2) * (1 + h2) / (1 + l2 + h2)) +
                          l2 * std::log(l2 * (1 + l2 + h2) / ((1 + l2) * (l2 + h2))) +
                          h2 * std::log(h2 * (1 + h2 + l2) / ((1 + h2) * (h2 + l2)));
  return (ll * std::atan(1 / ll) + hh * std::atan(1 / hh) - s * std::atan(1 / s) +
          0.25 * log_term) /
         (kPi * ll);
}

// The unit square's two triangles at height `z` over the xy plane, front down.
std::vector<InputTriangle> square_above(float z) {
  std::vector<InputTriangle> t;
  testing::add_quad(t, {0, 0, z}, {0, 1, 0}, {1, 0, 0}, 0);
  return t;
}

// F(A1 → A2) = mean over A1 of F(dA1 → A2), A1 the unit square at z = 0
// facing +z, sampled at grid × grid cell centres.
template <class PointFactor>
double area_to_area(int grid, PointFactor point_factor) {
  double sum = 0.0;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i)
      sum += point_factor(Vec3{(i + 0.5f) / grid, (j + 0.5f) / grid, 0.0f});
  return sum / (grid * grid);
}

TEST(RadiosityFormFactor, ContourIntegralMatchesParallelSquares) {
  const std::vector<Vec3> square{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const double f = area_to_area(64, [&](Vec3 p) {
    return point_to_polygon_form_factor(p, {0, 0, 1}, square);
  });
  EXPECT_NEAR(f, parallel_rectangles(1, 1, 1), 0.01 * parallel_rectangles(1, 1, 1));
  EXPECT_NEAR(parallel_rectangles(1, 1, 1), 0.19982, 1e-4);  // Howell's table
}

TEST(RadiosityFormFactor, ContourIntegralMatchesPerpendicularSquares) {
  // The receiver: the unit square at z = 0; the source: the unit square
  // standing on its edge y = 1.
  const std::vector<Vec3> wall{{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}};
  const double f = area_to_area(128, [&](Vec3 p) {
    return point_to_polygon_form_factor(p, {0, 0, 1}, wall);
  });
  const double exact = perpendicular_rectangles(1, 1, 1);
  EXPECT_NEAR(exact, 0.20004, 1e-4);
  EXPECT_NEAR(f, exact, 0.01 * exact);
}

TEST(RadiosityFormFactor, RayCastMatchesParallelAndPerpendicularSquares) {
  const std::vector<InputTriangle> above = square_above(1.0f);
  std::vector<InputTriangle> wall;
  testing::add_quad(wall, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 0);  // y = 1, facing −y
  for (const auto& [source, exact] : {std::pair{above, parallel_rectangles(1, 1, 1)},
                                      std::pair{wall, perpendicular_rectangles(1, 1, 1)}}) {
    // The source is in the BVH: its own rays must not find it an occluder.
    const Accel accel = testing::accel_of(source);
    const double f = area_to_area(24, [&](Vec3 p) {
      double sum = 0.0;
      for (const InputTriangle& t : source)
        sum += ray_cast_form_factor(&accel, p, {0, 0, 1},
                                    {t.positions[0], t.positions[1], t.positions[2]}, 16, 1e-4f);
      return sum;
    });
    EXPECT_NEAR(f, exact, 0.01 * exact);
  }
}

TEST(RadiosityFormFactor, HemicubeMatchesDiskAndSquares) {
  Hemicube hemicube(256);
  // A point under a coaxial disk of radius 1 at height 1: F = R² / (h² + R²).
  ItemTriangles disk;
  const int segments = 256;
  for (int k = 0; k < segments; ++k) {
    const double a0 = 2 * kPi * k / segments, a1 = 2 * kPi * (k + 1) / segments;
    add_item_triangle(disk, {0, 0, 1},
                      {static_cast<float>(std::cos(a1)), static_cast<float>(std::sin(a1)), 1},
                      {static_cast<float>(std::cos(a0)), static_cast<float>(std::sin(a0)), 1}, 0);
  }
  std::vector<float> f(1, 0.0f);
  hemicube.add_form_factors(disk, {0, 0, 0}, {0, 0, 1}, 1e-3f, 10.0f, f);
  EXPECT_NEAR(f[0], 0.5, 0.005);
  // Area to area: parallel squares, hemicubes over the lower square.
  ItemTriangles square;
  for (const InputTriangle& t : square_above(1.0f))
    add_item_triangle(square, t.positions[0], t.positions[1], t.positions[2], 0);
  const double parallel = area_to_area(12, [&](Vec3 p) {
    std::vector<float> one(1, 0.0f);
    hemicube.add_form_factors(square, p, {0, 0, 1}, 1e-3f, 10.0f, one);
    return one[0];
  });
  EXPECT_NEAR(parallel, parallel_rectangles(1, 1, 1), 0.01 * parallel_rectangles(1, 1, 1));
}

TEST(RadiosityFormFactor, HemicubeErrorFallsWithResolution) {
  // A point to a unit square tilted over it: exact by the contour integral.
  const std::vector<Vec3> polygon{
      {-0.3f, -0.2f, 0.7f}, {0.8f, -0.1f, 0.9f}, {0.7f, 0.9f, 1.2f}, {-0.4f, 0.8f, 1.0f}};
  const double exact = point_to_polygon_form_factor({0, 0, 0}, {0, 0, 1}, polygon);
  ItemTriangles items;
  add_item_triangle(items, polygon[0], polygon[1], polygon[2], 0);
  add_item_triangle(items, polygon[0], polygon[2], polygon[3], 0);
  std::vector<double> errors;
  for (int resolution : {8, 32, 128, 512}) {
    Hemicube hemicube(resolution);
    std::vector<float> f(1, 0.0f);
    hemicube.add_form_factors(items, {0, 0, 0}, {0, 0, 1}, 1e-3f, 10.0f, f);
    errors.push_back(std::abs(f[0] - exact) / exact);
  }
  for (size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1]) << k;
  EXPECT_LT(errors.back(), 0.002);
}

TEST(RadiosityFormFactor, HemicubeAgreesWithRayCastInAnOccludedRoom) {
  // The closed box with a block standing in it; the walls are the items.
  std::vector<InputTriangle> room = testing::closed_box(2.0f, 0, 0);
  std::vector<InputTriangle> block;
  testing::add_quad(block, {0.6f, 0.0f, 0.6f}, {0, 0.8f, 0}, {0.8f, 0, 0}, 0);  // z = 0.6, −z
  testing::add_quad(block, {0.6f, 0.8f, 0.6f}, {0, 0, 0.8f}, {0.8f, 0, 0}, 0);  // top, +y
  testing::add_quad(block, {0.6f, 0.0f, 0.6f}, {0, 0, 0.8f}, {0, 0.8f, 0}, 0);  // x = 0.6, −x
  std::vector<InputTriangle> all = room;
  all.insert(all.end(), block.begin(), block.end());
  const Accel accel = testing::accel_of(all);
  ItemTriangles items;
  for (size_t k = 0; k < all.size(); ++k)
    add_item_triangle(items, all[k].positions[0], all[k].positions[1], all[k].positions[2],
                      static_cast<uint32_t>(k / 2));  // a quad per item
  Hemicube hemicube(256);
  for (const Vec3 point : {Vec3{0.3f, 0.0f, 1.7f}, Vec3{1.5f, 0.0f, 0.4f}}) {
    std::vector<float> f(items.item_count, 0.0f);
    hemicube.add_form_factors(items, point, {0, 1, 0}, 1e-3f, 10.0f, f);
    double total_hemicube = 0.0;
    for (size_t item = 1; item < f.size(); ++item) {  // item 0 is the floor
      double rays = 0.0;
      for (size_t k = item * 2; k < item * 2 + 2; ++k)
        rays += ray_cast_form_factor(
            &accel, point, {0, 1, 0},
            {all[k].positions[0], all[k].positions[1], all[k].positions[2]}, 1024, 1e-4f);
      total_hemicube += f[item];
      if (rays > 0.02) {
        EXPECT_NEAR(f[item], rays, 0.02 * rays) << "item " << item;
      }
    }
    EXPECT_NEAR(total_hemicube, 1.0, 1e-3);  // a closed room: everything is seen
  }
}

TEST(RadiosityFormFactor, AdaptiveSamplingKeepsTheErrorNearItsBudget) {
  // Small sources over a floor, half hidden behind a wall: receivers far
  // from a source take one ray, near ones many, and each stays within a few
  // times the factor a ray stands for of the fully sampled value.
  std::vector<InputTriangle> scene;
  testing::add_quad(scene, {0.0f, 0.5f, 1.0f}, {0, 0.5f, 0}, {2.0f, 0, 0}, 0);  // a wall z = 1
  const Accel accel = testing::accel_of(scene);
  constexpr float kPerSample = 1e-3f;
  int differing = 0;
  for (int s = 0; s < 4; ++s) {
    const float x = 0.3f + 0.5f * static_cast<float>(s),
                size = 0.05f + 0.1f * static_cast<float>(s);
    const SourceTriangle source{
        {x, 1.5f, 1.0f}, {x + size, 1.5f, 1.0f}, {x, 1.5f, 1.0f + size}};  // facing −y
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) {
        const Vec3 point{0.05f * static_cast<float>(i), 0.0f, 0.05f * static_cast<float>(j)};
        const float full = ray_cast_form_factor(&accel, point, {0, 1, 0}, source, 64, 1e-4f);
        const float adaptive =
            ray_cast_form_factor(&accel, point, {0, 1, 0}, source, 64, 1e-4f, kPerSample);
        ASSERT_GE(adaptive, 0.0f);
        EXPECT_NEAR(adaptive, full, 4.0f * kPerSample) << s << " " << i << " " << j;
        differing += adaptive != full;
      }
  }
  EXPECT_GT(differing, 0);  // fewer rays did change some values: the budget was used
}

TEST(RadiosityFormFactor, DegenerateInputGivesZero) {
  const float nan = std::nanf(""), inf = INFINITY;
  const std::vector<Vec3> bad{{nan, 0, 1}, {1, 0, 1}, {1, 1, 1}};
  EXPECT_EQ(point_to_polygon_form_factor({0, 0, 0}, {0, 0, 1}, bad), 0.0f);
  EXPECT_EQ(point_to_polygon_form_factor({0, 0, 0}, {0, 0, 1}, std::span<const Vec3>{}), 0.0f);
  EXPECT_EQ(ray_cast_form_factor(nullptr, {0, 0, 0}, {0, 0, 1}, {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}},
                                 16, 0.0f),
            0.0f);
  EXPECT_EQ(ray_cast_form_factor(nullptr, {inf, 0, 0}, {0, 0, 1}, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}},
                                 16, 0.0f),
            0.0f);
  const float huge =
      ray_cast_form_factor(nullptr, {0, 0, 0}, {0, 0, 1},
                           {{0, 0, 1e30f}, {1e30f, 0, 1e30f}, {0, 1e30f, 1e30f}}, 16, 0.0f);
  EXPECT_TRUE(std::isfinite(huge));
  EXPECT_GE(huge, 0.0f);
  Hemicube hemicube(16);
  ItemTriangles items;
  add_item_triangle(items, {nan, 0, 1}, {1e30f, 0, 1}, {0, inf, 1}, 0);
  std::vector<float> f(1, 0.0f);
  hemicube.add_form_factors(items, {0, 0, 0}, {0, 0, 1}, 1e-3f, 10.0f, f);
  hemicube.add_form_factors(items, {0, 0, 0}, {0, 0, 0}, 1e-3f, 10.0f, f);  // no normal
  hemicube.add_form_factors(items, {0, 0, 0}, {0, 0, 1}, 0.0f, 10.0f, f);   // no near plane
  EXPECT_TRUE(std::isfinite(f[0]));
}

}  // namespace
}  // namespace candela::gi::radiosity
