#include "core/mat.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/transform.hpp"

namespace candela {
namespace {

void expect_near(const Mat4& a, const Mat4& b, float tolerance) {
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(a.elements[i], b.elements[i], tolerance) << "element " << i;
}

Mat4 random_affine(std::mt19937& rng) {
  std::uniform_real_distribution<float> angle(-180.0f, 180.0f), coordinate(-5.0f, 5.0f),
      factor(0.2f, 3.0f);
  return translate({coordinate(rng), coordinate(rng), coordinate(rng)}) *
         rotate(angle(rng), {coordinate(rng), coordinate(rng), coordinate(rng) + 0.1f}) *
         scale({factor(rng), factor(rng), factor(rng)});
}

TEST(Mat4, ColumnMajorLayoutMatchesOpenGL) {
  // glTranslate's matrix has the offset in elements 12..14 (spec §2.11.2).
  Mat4 t = translate({1, 2, 3});
  EXPECT_EQ(t.elements[12], 1.0f);
  EXPECT_EQ(t.elements[13], 2.0f);
  EXPECT_EQ(t.elements[14], 3.0f);
  EXPECT_EQ(t(0, 3), 1.0f);
  float raw[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  Mat4 m = Mat4::from_column_major(raw);
  EXPECT_EQ(m(1, 0), 2.0f);  // row 1 of column 0
  EXPECT_EQ(m(0, 1), 5.0f);
  EXPECT_EQ(m.column(3), Vec4(13, 14, 15, 16));
  EXPECT_EQ(m.row(0), Vec4(1, 5, 9, 13));
}

TEST(Mat4, ProductAppliesRightFactorFirst) {
  Vec4 p(1, 0, 0, 1);
  Mat4 m = translate({10, 0, 0}) * scale({2, 2, 2});  // scale, then translate
  EXPECT_EQ(m * p, Vec4(12, 0, 0, 1));
  EXPECT_EQ(transpose(transpose(m)), m);
}

TEST(Mat4, InverseOfRandomAffineIsIdentity) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Mat4 m = random_affine(rng);
    bool invertible = false;
    Mat4 inverse_m = inverse(m, &invertible);
    ASSERT_TRUE(invertible);
    expect_near(m * inverse_m, Mat4::identity(), 1e-4f);
    expect_near(inverse_m * m, Mat4::identity(), 1e-4f);
  }
}

TEST(Mat4, InverseOfProjection) {
  Mat4 p = frustum(-1, 1, -0.75f, 0.75f, 1, 100);
  bool invertible = false;
  expect_near(p * inverse(p, &invertible), Mat4::identity(), 1e-4f);
  EXPECT_TRUE(invertible);
}

TEST(Mat4, SingularReportsAndReturnsIdentity) {
  bool invertible = true;
  EXPECT_EQ(inverse(scale({1, 0, 1}), &invertible), Mat4::identity());
  EXPECT_FALSE(invertible);
  Mat4 nan_matrix = Mat4::identity();
  nan_matrix(0, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(inverse(nan_matrix, &invertible), Mat4::identity());
  EXPECT_FALSE(invertible);
  EXPECT_FLOAT_EQ(determinant(scale({2, 3, 4})), 24.0f);
}

TEST(Mat3, InverseAndDeterminant) {
  Mat3 m = Mat3::from_columns({2, 0, 1}, {1, 3, 0}, {0, 1, 4});
  EXPECT_FLOAT_EQ(determinant(m), 2 * (12 - 0) - 1 * (0 - 1) + 0);
  Mat3 product = m * inverse(m);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(product(i, j), i == j ? 1.0f : 0.0f, 1e-6f);
  bool invertible = true;
  inverse(Mat3{}, &invertible);
  EXPECT_FALSE(invertible);
}

TEST(Mat4, InverseTransposeKeepsNormalsPerpendicular) {
  // Under a non-uniform scale a tangent and its normal must stay perpendicular
  // when the normal goes through (M⁻¹)ᵀ (spec §2.11.3).
  std::mt19937 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    Mat4 m = random_affine(rng);
    Vec3 tangent = normalize(Vec3(1, 2, -1));
    Vec3 normal = normalize(Vec3(1, 0, 1));  // perpendicular to tangent
    ASSERT_NEAR(dot(tangent, normal), 0.0f, 1e-6f);
    Vec3 moved_tangent = transform_vector(m, tangent);
    Vec3 moved_normal = inverse_transpose(m) * normal;
    EXPECT_NEAR(dot(normalize(moved_tangent), normalize(moved_normal)), 0.0f, 1e-4f);
  }
}

}  // namespace
}  // namespace candela
