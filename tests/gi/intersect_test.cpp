#include "gi/raytrace/intersect.hpp"

#include <gtest/gtest.h>

#include <random>

namespace candela::gi {
namespace {

// The four-wide test answers exactly as the scalar one, lane by lane,
// including rays through shared vertices (exact zero edge values, decided in
// double) and unused lanes.
TEST(Intersect, TriangleGroupAgreesWithTheScalarTest) {
  std::mt19937 random(31);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  int hits = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    TriangleGroup group{};
    Vec3 vertices[4][3];
    const int used = 1 + trial % 4;
    for (int lane = 0; lane < 4; ++lane) {
      for (Vec3& v : vertices[lane]) v = {unit(random), unit(random), unit(random) - 3.0f};
      // Every few trials, lanes share a vertex the ray is aimed at.
      if (trial % 3 == 0) vertices[lane][0] = {0.1f, 0.2f, -3.0f};
      for (int axis = 0; axis < 3; ++axis) {
        group.a[axis][lane] = vertices[lane][0][axis];
        group.b[axis][lane] = vertices[lane][1][axis];
        group.c[axis][lane] = vertices[lane][2][axis];
      }
      group.primitive[lane] = lane < used ? static_cast<uint32_t>(lane) : kNoPrimitive;
    }
    const Vec3 origin{unit(random) * 0.2f, unit(random) * 0.2f, 1.0f};
    const Vec3 target = trial % 3 == 0 ? Vec3{0.1f, 0.2f, -3.0f}
                                       : Vec3{unit(random) * 0.5f, unit(random) * 0.5f, -3.0f};
    const Vec3 direction = target - origin;
    const RayTriangleSetup setup = setup_ray_triangle(direction);
    float t = kInfinity, b1 = 0, b2 = 0;
    const int lane = intersect_triangle_group(setup, origin, 0.0f, group, t, b1, b2);
    float best = kInfinity, e1 = 0, e2 = 0;
    int expected = -1;
    for (int k = 0; k < used; ++k)
      if (intersect_triangle(setup, origin, 0.0f, vertices[k][0], vertices[k][1], vertices[k][2],
                             best, e1, e2))
        expected = k;
    ASSERT_EQ(lane >= 0, expected >= 0) << trial;
    if (lane < 0) continue;
    ++hits;
    EXPECT_NEAR(t, best, 1e-6f * best) << trial;
    if (lane != expected) {
      EXPECT_NEAR(t, best, 1e-6f * best) << "only a tie may pick another lane";
    } else {
      EXPECT_NEAR(b1, e1, 1e-6f);
      EXPECT_NEAR(b2, e2, 1e-6f);
    }
  }
  EXPECT_GT(hits, 300);
}

}  // namespace
}  // namespace candela::gi
