#include "core/vec.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace candela {
namespace {

TEST(Vec, ComponentwiseArithmetic) {
  EXPECT_EQ(Vec3(1, 2, 3) + Vec3(1, 1, 1), Vec3(2, 3, 4));
  EXPECT_EQ(Vec3(1, 2, 3) - Vec3(1, 1, 1), Vec3(0, 1, 2));
  EXPECT_EQ(Vec3(1, 2, 3) * 2.0f, Vec3(2, 4, 6));
  EXPECT_EQ(2.0f * Vec2(1, -2), Vec2(2, -4));
  EXPECT_EQ(Vec4(2, 4, 6, 8) / 2.0f, Vec4(1, 2, 3, 4));
  EXPECT_EQ(-Vec2i(1, -2), Vec2i(-1, 2));
  EXPECT_EQ(Vec3(1, 2, 3) * Vec3(2, 3, 4), Vec3(2, 6, 12));
  Vec3 a(1, 1, 1);
  a += Vec3(1, 2, 3);
  a *= 2.0f;
  EXPECT_EQ(a, Vec3(4, 6, 8));
}

TEST(Vec, DotCrossLength) {
  EXPECT_FLOAT_EQ(dot(Vec3(1, 2, 3), Vec3(4, 5, 6)), 32.0f);
  EXPECT_EQ(cross(Vec3(1, 0, 0), Vec3(0, 1, 0)), Vec3(0, 0, 1));
  EXPECT_EQ(cross(Vec3(0, 1, 0), Vec3(1, 0, 0)), Vec3(0, 0, -1));
  EXPECT_FLOAT_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0f);  // counter-clockwise is positive
  EXPECT_FLOAT_EQ(length(Vec3(3, 4, 12)), 13.0f);
  EXPECT_NEAR(length(normalize(Vec3(3, -7, 2))), 1.0f, 1e-6f);
}

TEST(Vec, NormalizeZeroStaysZero) {
  EXPECT_EQ(normalize(Vec3(0, 0, 0)), Vec3(0, 0, 0));
  Vec3 nan_vector(std::numeric_limits<float>::quiet_NaN(), 0, 0);
  Vec3 result = normalize(nan_vector);  // must not trap; NaN propagates as NaN
  EXPECT_TRUE(result.x != result.x);
}

TEST(Vec, MinMaxLerpIndexing) {
  EXPECT_EQ(min(Vec2(1, 5), Vec2(3, 2)), Vec2(1, 2));
  EXPECT_EQ(max(Vec2(1, 5), Vec2(3, 2)), Vec2(3, 5));
  EXPECT_EQ(lerp(Vec2(0, 0), Vec2(10, 20), 0.25f), Vec2(2.5f, 5.0f));
  Vec4 v(1, 2, 3, 4);
  v[2] = 9;
  EXPECT_EQ(v[0] + v[1] + v[2] + v[3], 16.0f);
  EXPECT_EQ(v.xyz(), Vec3(1, 2, 9));
  EXPECT_EQ(perspective_divide(Vec4(2, 4, 6, 2)), Vec3(1, 2, 3));
  static_assert(Vec3(1, 2, 3) + Vec3(1, 1, 1) == Vec3(2, 3, 4), "constexpr arithmetic");
}

}  // namespace
}  // namespace candela
