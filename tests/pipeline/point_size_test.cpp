// pipeline/point_size.hpp: the derived point size of GL 1.4 §3.3 against
// the formula written out, on and off the view axis.
#include "pipeline/point_size.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace candela::pipeline {
namespace {

PointParameters with_attenuation(float a, float b, float c) {
  PointParameters p;
  p.attenuation = {a, b, c};
  return p;
}

TEST(PointSize, DefaultAttenuationIsNotAttenuated) {
  EXPECT_FALSE(PointParameters{}.attenuated());
  EXPECT_TRUE(with_attenuation(1, 0, 0.001f).attenuated());
  EXPECT_TRUE(with_attenuation(2, 0, 0).attenuated());
}

// d is the distance to the eye, not |z_eye| (which Mesa uses): a point at
// eye (3, 0, -4) is 5 away, so size 100 under (0, 0, 1) becomes 20, not 25.
TEST(PointSize, DistanceIsTheEyeDistanceOffTheAxis) {
  const PointParameters quadratic = with_attenuation(0, 0, 1);
  EXPECT_FLOAT_EQ(derived_point_size(quadratic, 100, {3, 0, -4, 1}), 20.0f);
  EXPECT_FLOAT_EQ(derived_point_size(quadratic, 100, {0, 0, -4, 1}), 25.0f);
  EXPECT_FLOAT_EQ(derived_point_size(with_attenuation(0, 1, 0), 30, {0, 5, 0, 1}),
                  30 / std::sqrt(5.0f));
}

TEST(PointSize, EyeCoordinatesAreHomogeneous) {
  EXPECT_FLOAT_EQ(derived_point_size(with_attenuation(0, 0, 1), 40, {0, 0, -8, 2}), 10.0f);
}

TEST(PointSize, MatchesTheFormulaForMixedCoefficients) {
  const PointParameters p = with_attenuation(0.6f, 0.2f, 0.05f);
  for (float d : {0.5f, 1.0f, 2.5f, 7.0f, 30.0f}) {
    const float expected = 17.0f * std::sqrt(1.0f / (0.6f + 0.2f * d + 0.05f * d * d));
    EXPECT_NEAR(derived_point_size(p, 17, {0, 0, -d, 1}), expected, 1e-4f * expected) << d;
  }
}

TEST(PointSize, ClampedToTheMinimumAndMaximum) {
  PointParameters p = with_attenuation(0, 0, 1);
  p.size_min = 3;
  p.size_max = 9.5f;
  EXPECT_EQ(derived_point_size(p, 100, {0, 0, -2, 1}), 9.5f);
  EXPECT_EQ(derived_point_size(p, 10, {0, 0, -20, 1}), 3.0f);
  EXPECT_FLOAT_EQ(derived_point_size(p, 10, {0, 0, -2, 1}), 5.0f);
  // Without attenuation the clamp still applies (§3.3; Mesa does the same).
  EXPECT_EQ(clamp_point_size(p, 20), 9.5f);
  EXPECT_EQ(clamp_point_size(p, 1), 3.0f);
}

TEST(PointSize, DegenerateDenominatorsStayFinite) {
  PointParameters zero = with_attenuation(0, 0, 0);
  EXPECT_EQ(derived_point_size(zero, 4, {0, 0, -1, 1}), zero.size_max);  // 1/sqrt(0): the maximum
  // A negative a + b·d + c·d²: its magnitude (llvmpipe's reciprocal square root).
  EXPECT_FLOAT_EQ(derived_point_size(with_attenuation(-4, 0, 0), 6, {0, 0, -1, 1}), 3.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PointParameters p;
  EXPECT_EQ(clamp_point_size(p, nan), p.size_max);
  EXPECT_FALSE(std::isnan(derived_point_size(with_attenuation(nan, 0, 0), 4, {0, 0, -1, 1})));
}

}  // namespace
}  // namespace candela::pipeline
