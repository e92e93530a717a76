#include "core/image.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace candela {
namespace {

TEST(Image, StoresRowsTopDown) {
  ImageRgba8 image(3, 2, {1, 2, 3, 4});
  EXPECT_EQ(image.width(), 3);
  EXPECT_EQ(image.height(), 2);
  EXPECT_EQ(image.at(2, 1), (Rgba8{1, 2, 3, 4}));
  image.at(1, 1) = {9, 9, 9, 9};
  EXPECT_EQ(image.row(1)[1], (Rgba8{9, 9, 9, 9}));
  EXPECT_EQ(&image.row(1)[0], &image.data()[3]);
  ImageRgba8 flipped = flipped_vertically(image);
  EXPECT_EQ(flipped.at(1, 0), (Rgba8{9, 9, 9, 9}));
}

TEST(Image, SetClippedIgnoresOutside) {
  DepthBuffer depth(4, 4, 1.0f);
  depth.set_clipped(-1, 0, 0.0f);
  depth.set_clipped(4, 0, 0.0f);
  depth.set_clipped(0, 1 << 30, 0.0f);
  depth.set_clipped(3, 3, 0.5f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(depth.at(x, y), (x == 3 && y == 3) ? 0.5f : 1.0f);
}

TEST(Image, NegativeSizeIsEmpty) {
  ImageRgbaF image(-5, 10);
  EXPECT_TRUE(image.empty());
  EXPECT_EQ(image.width(), 0);
}

TEST(Image, FloatToUnormRoundsAndClamps) {
  EXPECT_EQ(to_unorm8(0.0f), 0);
  EXPECT_EQ(to_unorm8(1.0f), 255);
  EXPECT_EQ(to_unorm8(0.5f), 128);
  EXPECT_EQ(to_unorm8(-3.0f), 0);
  EXPECT_EQ(to_unorm8(7.0f), 255);
  EXPECT_EQ(to_unorm8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(to_unorm8(std::numeric_limits<float>::infinity()), 255);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(to_unorm8(static_cast<float>(i) / 255.0f), i);
  EXPECT_EQ(to_rgba8(to_float(Rgba8{10, 20, 30, 40})), (Rgba8{10, 20, 30, 40}));
}

}  // namespace
}  // namespace candela
