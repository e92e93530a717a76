// glRasterPos, glWindowPos and glBitmap on a real 16×8 OSMesa buffer: the
// spec's behaviour where Mesa departs (the raster colour is clamped), and
// bad arguments (NaN, huge positions and sizes) that must neither crash nor
// write outside the buffer.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

class BitmapTest : public OsmesaTest {
 protected:
  // Pixels equal to (r, g, b) in the RGBA8 buffer.
  int count_pixels(int r, int g, int b) const {
    int count = 0;
    for (int i = 0; i < kWidth * kHeight; ++i)
      count += buffer[4 * i] == r && buffer[4 * i + 1] == g && buffer[4 * i + 2] == b;
    return count;
  }
};

// 8×8 set bits at the default unpack alignment of 4: rows of 4 bytes.
constexpr std::array<GLubyte, 32> kSolidBits = [] {
  std::array<GLubyte, 32> bits{};
  bits.fill(0xFF);
  return bits;
}();
const GLubyte* const kSolid = kSolidBits.data();

TEST_F(BitmapTest, RasterColorIsClampedAsTheSpecSays) {
  glColor4f(2, -1, 0.5f, 3);
  glRasterPos2f(0, 0);
  GLfloat color[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[1], 0.0f);
  EXPECT_EQ(color[2], 0.5f);
  EXPECT_EQ(color[3], 1.0f);
}

TEST_F(BitmapTest, BitmapCoversExactlyItsSetBits) {
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 0, 0);
  glWindowPos2i(2, 1);
  const GLubyte checker[4] = {0xA0, 0x50, 0xA0, 0x50};  // 4×4, bits 1010 / 0101
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);                // one byte per row
  glBitmap(4, 4, 0, 0, 0, 0, checker);
  glFinish();
  EXPECT_EQ(count_pixels(255, 0, 0), 8);
  auto red = [&](int x, int y) { return buffer[4 * (y * kWidth + x)] == 255; };
  EXPECT_TRUE(red(2, 1));
  EXPECT_FALSE(red(3, 1));
  EXPECT_TRUE(red(3, 2));
  EXPECT_TRUE(red(5, 4));
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(BitmapTest, HugeAndNonFinitePositionsDrawNothingAndKeepTheBuffer) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  glColor3f(1, 1, 1);
  for (float x : {nan, inf, -inf, 1e30f, -1e30f, 3e9f}) {
    glWindowPos2f(x, 2);
    glBitmap(8, 8, 0, 0, 0, 0, kSolid);
    glWindowPos2f(2, x);
    glBitmap(8, 8, 0, 0, 0, 0, kSolid);
    glWindowPos2f(2, 2);
    glBitmap(8, 8, x, 0, 0, 0, kSolid);
    glBitmap(0, 0, 0, 0, x, x, nullptr);  // moves the position somewhere absurd
    glBitmap(8, 8, 0, 0, 0, 0, kSolid);
  }
  glRasterPos2f(nan, 0);
  EXPECT_EQ(get_integer(GL_CURRENT_RASTER_POSITION_VALID), GL_FALSE);
  glBitmap(8, 8, 0, 0, 0, 0, kSolid);
  glFinish();
  EXPECT_EQ(count_pixels(0, 0, 255), kWidth * kHeight);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(BitmapTest, OversizedBitmapIsOutOfMemoryNotACrash) {
  const std::vector<GLubyte> row(8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 1);  // every row reads the same 1-pixel-wide memory
  glBitmap(1 << 20, 1 << 20, 0, 0, 3, 0, row.data());
  EXPECT_EQ(error(), GL_OUT_OF_MEMORY);
  EXPECT_EQ(get_float(GL_CURRENT_RASTER_POSITION), 0.0f) << "not moved";
}

TEST_F(BitmapTest, ErrorsFollowTheSpec) {
  glBitmap(-1, 1, 0, 0, 0, 0, kSolid);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glBegin(GL_POINTS);
  glBitmap(1, 1, 0, 0, 0, 0, kSolid);
  glRasterPos2f(0, 0);
  glWindowPos2f(0, 0);
  glEnd();
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl::testing
