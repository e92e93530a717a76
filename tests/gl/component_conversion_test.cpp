// Colour/normal component conversion against the floats Mesa (llvmpipe)
// stores, read back with glGetFloatv(GL_CURRENT_COLOR) by a probe program;
// and the spec's formula (table 2.9) over every byte and short.
#include "gl/component_conversion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace candela::gl {
namespace {

template <class T>
void expect_mesa_values(const std::vector<std::pair<T, float>>& table) {
  for (const auto& [value, mesa] : table)
    EXPECT_EQ(normalized_to_float(value), mesa) << "component " << +value;
}

TEST(ComponentConversion, ByteMatchesMesa) {
  expect_mesa_values<GLbyte>({
      {-128, -0x1p+0f},
      {-127, -0x1.fbfbfep-1f},
      {-64, -0x1.fdfep-2f},
      {-1, -0x1.010102p-8f},
      {0, 0x1.010102p-8f},
      {1, 0x1.818184p-7f},
      {63, 0x1.fdfep-2f},
      {100, 0x1.939396p-1f},
      {126, 0x1.fbfbfep-1f},
      {127, 0x1p+0f},
  });
}

TEST(ComponentConversion, UbyteMatchesMesa) {
  expect_mesa_values<GLubyte>({
      {0, 0x0p+0f},
      {1, 0x1.010102p-8f},
      {2, 0x1.010102p-7f},
      {77, 0x1.353536p-2f},
      {127, 0x1.fdfdfep-2f},
      {128, 0x1.010102p-1f},
      {200, 0x1.919192p-1f},
      {254, 0x1.fdfdfep-1f},
      {255, 0x1p+0f},
  });
}

TEST(ComponentConversion, ShortMatchesMesa) {
  expect_mesa_values<GLshort>({
      {-32768, -0x1p+0f},
      {-32767, -0x1.fffcp-1f},
      {-1000, -0x1.f3c1f4p-6f},
      {-1, -0x1.0001p-16f},
      {0, 0x1.0001p-16f},
      {1, 0x1.80018p-15f},
      {12345, 0x1.81cd82p-2f},
      {32766, 0x1.fffcp-1f},
      {32767, 0x1p+0f},
  });
}

TEST(ComponentConversion, UshortMatchesMesa) {
  expect_mesa_values<GLushort>({
      {0, 0x0p+0f},
      {1, 0x1.0001p-16f},
      {2, 0x1.0001p-15f},
      {1000, 0x1.f401f4p-7f},
      {32767, 0x1.fffep-2f},
      {32768, 0x1.0001p-1f},
      {65534, 0x1.fffep-1f},
      {65535, 0x1p+0f},
  });
}

TEST(ComponentConversion, IntMatchesMesa) {
  expect_mesa_values<GLint>({
      {std::numeric_limits<GLint>::min(), -0x1p+0f},
      {-2147483647, -0x1p+0f},
      {-123456789, -0x1.d6f346p-5f},
      {-65536, -0x1.ffffp-16f},
      {-1, -0x1p-32f},
      {0, 0x1p-32f},
      {1, 0x1.8p-31f},
      {65536, 0x1.00008p-15f},
      {987654321, 0x1.d6f346p-2f},
      {2147483646, 0x1p+0f},
      {2147483647, 0x1p+0f},
  });
}

TEST(ComponentConversion, UintMatchesMesa) {
  expect_mesa_values<GLuint>({
      {0u, 0x0p+0f},
      {1u, 0x1p-32f},
      {2u, 0x1p-31f},
      {65535u, 0x1.fffep-17f},
      {2147483647u, 0x1p-1f},
      {2147483648u, 0x1p-1f},
      {3735928559u, 0x1.bd5b7ep-1f},
      {4294967294u, 0x1p+0f},
      {4294967295u, 0x1p+0f},
  });
}

// Table 2.9 exactly, with rounding: the float is the nearest one to
// (2c + 1) / (2^b - 1) within an ulp or two (Mesa multiplies by a rounded
// reciprocal, so it need not be the correctly rounded quotient).
TEST(ComponentConversion, SignedFollowsTheSpecFormula) {
  for (int c = -128; c <= 127; ++c) {
    const double exact = (2.0 * c + 1.0) / 255.0;
    EXPECT_NEAR(normalized_to_float(static_cast<GLbyte>(c)), exact, 2e-7) << c;
  }
  for (int c = -32768; c <= 32767; ++c) {
    const double exact = (2.0 * c + 1.0) / 65535.0;
    ASSERT_NEAR(normalized_to_float(static_cast<GLshort>(c)), exact, 2e-7) << c;
  }
  std::mt19937 random(7);
  for (int i = 0; i < 10000; ++i) {
    const auto c = static_cast<GLint>(random());
    const double exact = (2.0 * c + 1.0) / 4294967295.0;
    ASSERT_NEAR(normalized_to_float(c), exact, 2e-7) << c;
  }
}

TEST(ComponentConversion, UnsignedFollowsTheSpecFormula) {
  for (int c = 0; c <= 255; ++c)
    EXPECT_EQ(normalized_to_float(static_cast<GLubyte>(c)), static_cast<float>(c / 255.0)) << c;
  for (int c = 0; c <= 65535; ++c)
    ASSERT_NEAR(normalized_to_float(static_cast<GLushort>(c)), c / 65535.0, 1e-7) << c;
}

TEST(ComponentConversion, EndsOfEveryRangeAreExact) {
  EXPECT_EQ(normalized_to_float(GLbyte{-128}), -1.0f);
  EXPECT_EQ(normalized_to_float(GLbyte{127}), 1.0f);
  EXPECT_EQ(normalized_to_float(GLshort{-32768}), -1.0f);
  EXPECT_EQ(normalized_to_float(GLshort{32767}), 1.0f);
  EXPECT_EQ(normalized_to_float(std::numeric_limits<GLint>::min()), -1.0f);
  EXPECT_EQ(normalized_to_float(std::numeric_limits<GLint>::max()), 1.0f);
  EXPECT_EQ(normalized_to_float(GLubyte{255}), 1.0f);
  EXPECT_EQ(normalized_to_float(GLushort{65535}), 1.0f);
  EXPECT_EQ(normalized_to_float(GLuint{0xFFFFFFFFu}), 1.0f);
  EXPECT_EQ(normalized_to_float(GLuint{0}), 0.0f);
}

TEST(ComponentConversion, FloatsPassThroughUnclamped) {
  EXPECT_EQ(normalized_to_float(2.5f), 2.5f);
  EXPECT_EQ(normalized_to_float(-7.0), -7.0f);
  EXPECT_TRUE(std::isnan(normalized_to_float(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_EQ(component_to_float(GLshort{-300}), -300.0f);
  EXPECT_EQ(component_to_float(GLint{1 << 24}), 16777216.0f);
}

}  // namespace
}  // namespace candela::gl
