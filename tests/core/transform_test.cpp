#include "core/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace candela {
namespace {

void expect_near(Vec4 a, Vec4 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
  EXPECT_NEAR(a.w, b.w, tolerance);
}

TEST(Transform, RotateIsCounterClockwiseAboutAxis) {
  expect_near(rotate(90, {0, 0, 1}) * Vec4(1, 0, 0, 1), {0, 1, 0, 1});
  expect_near(rotate(90, {1, 0, 0}) * Vec4(0, 1, 0, 1), {0, 0, 1, 1});
  expect_near(rotate(90, {0, 1, 0}) * Vec4(0, 0, 1, 1), {1, 0, 0, 1});
  // The axis is normalised first, as glRotate says.
  expect_near(rotate(90, {0, 0, 7}) * Vec4(1, 0, 0, 1), {0, 1, 0, 1});
  EXPECT_EQ(rotate(45, {0, 0, 0}), Mat4::identity());
}

TEST(Transform, RotateAboutACoordinateAxisKeepsThatAxisExact) {
  // The general formula gives u²(1 − c) + c = 0.99999994 for 90° in float;
  // an axis-aligned rotation leaves the axis row and column exactly 0 and 1
  // (as Mesa's glRotate), with the sign of the axis choosing the direction.
  for (const Vec3 axis : {Vec3{0, 0, 1}, Vec3{0, 0, -3}, Vec3{2, 0, 0}, Vec3{0, -1, 0}}) {
    const Mat4 m = rotate(90, axis);
    const int k = axis.x != 0 ? 0 : axis.y != 0 ? 1 : 2;
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(m(k, i), i == k ? 1.0f : 0.0f) << "axis " << k;
      EXPECT_EQ(m(i, k), i == k ? 1.0f : 0.0f) << "axis " << k;
    }
  }
  expect_near(rotate(90, {0, 0, -3}) * Vec4(1, 0, 0, 1), {0, -1, 0, 1});
  expect_near(rotate(90, {0, -1, 0}) * Vec4(0, 0, 1, 1), {-1, 0, 0, 1});
  expect_near(rotate(90, {2, 0, 0}) * Vec4(0, 1, 0, 1), {0, 0, 1, 1});
}

TEST(Transform, TranslateAndScale) {
  EXPECT_EQ(transform_point(translate({1, 2, 3}), {1, 1, 1}), Vec4(2, 3, 4, 1));
  EXPECT_EQ(transform_vector(translate({1, 2, 3}), {1, 1, 1}), Vec3(1, 1, 1));
  EXPECT_EQ(transform_point(scale({2, 3, 4}), {1, 1, 1}), Vec4(2, 3, 4, 1));
}

TEST(Transform, FrustumMapsNearAndFarPlanesToMinusOneAndOne) {
  Mat4 p = frustum(-2, 2, -1, 1, 1, 10);
  Vec3 near_corner = perspective_divide(p * Vec4(2, 1, -1, 1));
  EXPECT_NEAR(near_corner.x, 1.0f, 1e-6f);
  EXPECT_NEAR(near_corner.y, 1.0f, 1e-6f);
  EXPECT_NEAR(near_corner.z, -1.0f, 1e-6f);
  Vec3 far_centre = perspective_divide(p * Vec4(0, 0, -10, 1));
  EXPECT_NEAR(far_centre.z, 1.0f, 1e-5f);
  EXPECT_NEAR((p * Vec4(0, 0, -5, 1)).w, 5.0f, 1e-6f);  // w = −z_eye
}

TEST(Transform, OrthoMapsBoxToCube) {
  Mat4 o = ortho(0, 640, 0, 480, -1, 1);
  expect_near(o * Vec4(0, 0, 1, 1), {-1, -1, -1, 1});
  expect_near(o * Vec4(640, 480, -1, 1), {1, 1, 1, 1});
}

TEST(Transform, PerspectiveMatchesGluDefinition) {
  // gluPerspective: f = cot(fovy/2); element (0,0) = f/aspect, (1,1) = f.
  Mat4 p = perspective(60, 2.0f, 1, 100);
  float f = 1.0f / std::tan(radians(30.0f));
  EXPECT_NEAR(p(1, 1), f, 1e-5f);
  EXPECT_NEAR(p(0, 0), f / 2.0f, 1e-5f);
  EXPECT_NEAR(p(2, 2), -(100.0f + 1.0f) / 99.0f, 1e-5f);
  EXPECT_NEAR(p(2, 3), -2.0f * 100.0f / 99.0f, 1e-5f);
}

TEST(Transform, LookAtPutsEyeAtOriginLookingDownMinusZ) {
  Mat4 view = look_at({3, 4, 5}, {3, 4, 0}, {0, 1, 0});
  expect_near(view * Vec4(3, 4, 5, 1), {0, 0, 0, 1});
  expect_near(view * Vec4(3, 4, 0, 1), {0, 0, -5, 1});
  expect_near(view * Vec4(3, 5, 5, 1), {0, 1, 0, 1});  // up stays up
  Mat4 side_view = look_at({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  expect_near(side_view * Vec4(1, 0, 0, 1), {0, 0, -1, 1});
  expect_near(side_view * Vec4(0, 0, 1, 1), {1, 0, 0, 1});  // +z is to the right
}

}  // namespace
}  // namespace candela
