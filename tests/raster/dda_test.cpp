#include "raster/dda.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace candela::raster {
namespace {

TEST(Dda, KnownPixels) {
  const std::vector<Vec2i> expected{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(line_pixels_dda({0, 0}, {5, 2}), expected);
  const std::vector<Vec2i> steep{{2, 1}, {2, 2}, {1, 3}, {1, 4}};
  EXPECT_EQ(line_pixels_dda({2, 1}, {1, 4}), steep);
  const std::vector<Vec2i> point{{4, -4}};
  EXPECT_EQ(line_pixels_dda({4, -4}, {4, -4}), point);
}

TEST(Dda, CountEndpointsConnectivityAndDistance) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<int32_t> coord(-500, 500);
  for (int i = 0; i < 2000; ++i) {
    const Vec2i p0{coord(rng), coord(rng)}, p1{coord(rng), coord(rng)};
    const std::vector<Vec2i> pixels = line_pixels_dda(p0, p1);
    const int dx = std::abs(p1.x - p0.x), dy = std::abs(p1.y - p0.y);
    ASSERT_EQ(int(pixels.size()), std::max(dx, dy) + 1);
    EXPECT_EQ(pixels.front(), p0);
    EXPECT_EQ(pixels.back(), p1);
    const bool x_major = dx >= dy;
    for (size_t k = 0; k < pixels.size(); ++k) {
      const Vec2i p = pixels[k];
      // Distance along the minor axis from the true line, within half a
      // pixel up to the accumulated rounding.
      const double major = x_major ? p.x - p0.x : p.y - p0.y;
      const double d_major = x_major ? p1.x - p0.x : p1.y - p0.y;
      const double d_minor = x_major ? p1.y - p0.y : p1.x - p0.x;
      const double true_minor =
          (x_major ? p0.y : p0.x) + (d_major == 0 ? 0 : major * d_minor / d_major);
      ASSERT_LE(std::fabs((x_major ? p.y : p.x) - true_minor), 0.5 + 1e-9);
      if (k == 0) continue;
      ASSERT_EQ(std::abs(x_major ? p.x - pixels[k - 1].x : p.y - pixels[k - 1].y), 1);
      ASSERT_LE(std::abs(x_major ? p.y - pixels[k - 1].y : p.x - pixels[k - 1].x), 1);
    }
  }
}

}  // namespace
}  // namespace candela::raster
