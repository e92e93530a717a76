// examples/sphere_shading: it exits 0 and writes a 600×600 PNG whose three
// columns (flat, Gouraud, Phong) differ at subdivision level 1 (the top
// row), where they differ most: facets, a smooth but highlight-less
// Gouraud sphere, and a Phong highlight.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/png_io.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kCell = 200;

// Mean |a − b| over RGB of two cells of the top row, in 1/255 units.
double mean_difference(const candela::ImageRgba8& image, int column_a, int column_b) {
  double sum = 0;
  for (int y = 0; y < kCell; ++y) {
    for (int x = 0; x < kCell; ++x) {
      const candela::Rgba8 a = image.at(column_a * kCell + x, y);
      const candela::Rgba8 b = image.at(column_b * kCell + x, y);
      sum += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    }
  }
  return sum / (3.0 * kCell * kCell);
}

// The brightest green channel in a top-row cell: the highlight is white on
// a red sphere, so green is high only in a specular highlight.
int brightest_green(const candela::ImageRgba8& image, int column) {
  int best = 0;
  for (int y = 0; y < kCell; ++y)
    for (int x = 0; x < kCell; ++x) best = std::max<int>(best, image.at(column * kCell + x, y).g);
  return best;
}

TEST(SphereShadingExample, WritesThreeDifferentColumns) {
  fs::create_directories(EXAMPLES_OUTPUT_DIR);
  const fs::path output = fs::path(EXAMPLES_OUTPUT_DIR) / "sphere_shading.png";
  fs::remove(output);
  const std::string command =
      std::string("'") + SPHERE_SHADING_PATH + "' '" + output.string() + "' > /dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const candela::Result<candela::ImageRgba8> image = candela::read_png(output.string());
  ASSERT_TRUE(image.ok());
  ASSERT_EQ(image.value().width(), 3 * kCell);
  ASSERT_EQ(image.value().height(), 3 * kCell);
  const candela::ImageRgba8& png = image.value();
  EXPECT_GT(mean_difference(png, 0, 1), 2.0);  // flat ≠ Gouraud
  EXPECT_GT(mean_difference(png, 1, 2), 2.0);  // Gouraud ≠ Phong
  EXPECT_GT(mean_difference(png, 0, 2), 2.0);  // flat ≠ Phong
  // Per-pixel lighting finds the highlight inside a face; Gouraud, lighting
  // only the vertices of a level-1 sphere, does not.
  EXPECT_GT(brightest_green(png, 2), 200);
  EXPECT_LT(brightest_green(png, 1), 150);
}

}  // namespace
