#include <gtest/gtest.h>

#include "core/vec.hpp"

TEST(Vec, Adds) {
  EXPECT_EQ(candela::Vec3(1, 2, 3) + candela::Vec3(1, 1, 1), candela::Vec3(2, 3, 4));
}
