// glPixelStore and glReadPixels: formats, types, pack alignment, row
// length, skips, pixels outside the window, errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

class PixelsTest : public OsmesaTest {
 protected:
  PixelsTest() {
    // A distinct colour per pixel, written straight into the RGBA buffer
    // (y up: memory row 0 is window row 0).
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        unsigned char* p = buffer + (y * kWidth + x) * 4;
        p[0] = static_cast<unsigned char>(x * 15);
        p[1] = static_cast<unsigned char>(y * 30);
        p[2] = static_cast<unsigned char>(100 + x + y);
        p[3] = static_cast<unsigned char>(255 - x);
      }
  }
  const unsigned char* pixel(int x, int y) { return buffer + (y * kWidth + x) * 4; }
};

TEST_F(PixelsTest, PixelStoreValidatesAndRounds) {
  glPixelStorei(GL_PACK_ALIGNMENT, 3);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, -1);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glPixelStorei(GL_RGBA, 1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glPixelStoref(GL_PACK_ALIGNMENT, 2.6f);  // rounds to 3
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glPixelStoref(GL_PACK_ROW_LENGTH, 2.5f);
  EXPECT_EQ(get_integer(GL_PACK_ROW_LENGTH), 3);
  glPixelStoref(GL_PACK_SWAP_BYTES, 0.3f);  // Mesa: rounds to 0, so false
  EXPECT_EQ(get_integer(GL_PACK_SWAP_BYTES), 0);
  glPixelStorei(GL_UNPACK_LSB_FIRST, 5);
  EXPECT_EQ(get_integer(GL_UNPACK_LSB_FIRST), 1);
  glPixelStoref(GL_UNPACK_SKIP_ROWS, NAN);
  glPixelStoref(GL_UNPACK_SKIP_PIXELS, 1e30f);
  EXPECT_EQ(get_integer(GL_UNPACK_SKIP_ROWS), 0);
  EXPECT_EQ(get_integer(GL_UNPACK_SKIP_PIXELS), INT32_MAX);
  const GLenum names[] = {GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_IMAGE_HEIGHT,
                          GL_PACK_SKIP_IMAGES, GL_UNPACK_ALIGNMENT};
  const GLint values[] = {2, 3, 4, 5, 8};
  for (size_t i = 0; i < std::size(names); ++i) {
    glPixelStorei(names[i], values[i]);
    EXPECT_EQ(get_integer(names[i]), values[i]);
  }
  EXPECT_EQ(error(), GL_NO_ERROR);
  context().begin_end.active = true;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_integer(GL_PACK_ALIGNMENT), 4);
}

TEST_F(PixelsTest, ColourFormatsAsUnsignedBytes) {
  struct Case {
    GLenum format;
    int n;
    std::array<int, 4> channels;  // -1: luminance
  };
  const Case cases[] = {{GL_RGBA, 4, {0, 1, 2, 3}}, {GL_RGB, 3, {0, 1, 2}},
                        {GL_BGRA, 4, {2, 1, 0, 3}}, {GL_BGR, 3, {2, 1, 0}},
                        {GL_RED, 1, {0}},           {GL_GREEN, 1, {1}},
                        {GL_BLUE, 1, {2}},          {GL_ALPHA, 1, {3}},
                        {GL_LUMINANCE, 1, {-1}},    {GL_LUMINANCE_ALPHA, 2, {-1, 3}}};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const Case& c : cases) {
    std::vector<unsigned char> out(kWidth * kHeight * 4, 0);
    glReadPixels(0, 0, kWidth, kHeight, c.format, GL_UNSIGNED_BYTE, out.data());
    ASSERT_EQ(error(), GL_NO_ERROR) << c.format;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        for (int k = 0; k < c.n; ++k) {
          int channel = c.channels[static_cast<size_t>(k)];
          const unsigned char* p = pixel(x, y);
          int expected = channel >= 0 ? p[channel] : std::min(255, p[0] + p[1] + p[2]);
          ASSERT_EQ(out[static_cast<size_t>((y * kWidth + x) * c.n + k)], expected)
              << "format " << c.format << " at " << x << "," << y << " component " << k;
        }
  }
}

TEST_F(PixelsTest, FloatAndWiderTypes) {
  std::vector<float> f(kWidth * kHeight * 4);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_FLOAT, f.data());
  EXPECT_FLOAT_EQ(f[(3 * kWidth + 5) * 4 + 1], pixel(5, 3)[1] / 255.0f);
  std::vector<uint16_t> s(kWidth * kHeight * 4);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_SHORT, s.data());
  EXPECT_EQ(s[(3 * kWidth + 5) * 4 + 2], pixel(5, 3)[2] * 257);
  std::vector<int32_t> i(kWidth * kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_ALPHA, GL_INT, i.data());
  EXPECT_EQ(i[0], 2147483647);
  std::vector<int8_t> b(kWidth * kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_RED, GL_BYTE, b.data());
  EXPECT_EQ(b[15], std::lround(225 / 255.0 * 127));
  EXPECT_EQ(b[0], 0);
  // Packed: 8_8_8_8_REV is the RGBA bytes on a little-endian machine; 8_8_8_8 reversed.
  std::vector<uint32_t> rev(kWidth * kHeight), forward(kWidth * kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, rev.data());
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, forward.data());
  uint32_t memory;
  std::memcpy(&memory, pixel(7, 2), 4);
  EXPECT_EQ(rev[2 * kWidth + 7], memory);
  EXPECT_EQ(forward[2 * kWidth + 7], __builtin_bswap32(memory));
  std::vector<uint16_t> rgb565(kWidth * kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565.data());
  const unsigned char* p = pixel(7, 2);
  auto q = [](int v, int max) { return static_cast<int>(std::lround(v / 255.0 * max)); };
  EXPECT_EQ(rgb565[2 * kWidth + 7], q(p[0], 31) << 11 | q(p[1], 63) << 5 | q(p[2], 31));
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  std::vector<uint16_t> swapped(kWidth * kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, swapped.data());
  EXPECT_EQ(swapped[2 * kWidth + 7], __builtin_bswap16(rgb565[2 * kWidth + 7]));
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(PixelsTest, IntegerBuffersWidenByBitReplicationAsMesa) {
  // Mesa: 51 → 51 · 0x01010101 as GL_UNSIGNED_INT; 10-bit fields 51 → 204.
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  uint32_t u[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT, u);
  EXPECT_EQ(u[0], 858993459u);
  EXPECT_EQ(u[3], 3435973836u);
  uint32_t packed;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &packed);
  EXPECT_EQ(packed, 0x3319999au);  // probed from llvmpipe
  uint16_t rev;
  glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, &rev);
  EXPECT_EQ(rev, 0x9993u);
  float lum;
  glClearColor(0.8f, 0.8f, 0.8f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_FLOAT, &lum);
  EXPECT_EQ(lum, 1.0f) << "R + G + B clamped, as Mesa";
}

TEST_F(PixelsTest, AlignmentRowLengthAndSkips) {
  // 3×2 RGB bytes: 9-byte rows padded to 12 by the default alignment of 4.
  std::vector<unsigned char> out(64, 0xEE);
  glReadPixels(2, 1, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], pixel(2, 1)[0]);
  EXPECT_EQ(out[8], pixel(4, 1)[2]);
  EXPECT_EQ(out[9], 0xEE) << "padding untouched";
  EXPECT_EQ(out[12], pixel(2, 2)[0]);
  EXPECT_EQ(out[24], 0xEE);
  // Row length 5 pixels (15 bytes → 16), skip 1 pixel and 2 rows.
  std::fill(out.begin(), out.end(), 0xEE);
  glPixelStorei(GL_PACK_ROW_LENGTH, 5);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2);
  std::vector<unsigned char> big(128, 0xEE);
  glReadPixels(2, 1, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, big.data());
  EXPECT_EQ(big[32 + 3], pixel(2, 1)[0]);
  EXPECT_EQ(big[32 + 16 + 3 + 6 + 2], pixel(4, 2)[2]);
  EXPECT_EQ(big[32 + 2], 0xEE);
  EXPECT_EQ(big[32 + 16 + 12], 0xEE);
  // Alignment 8 with 4-byte floats: elements smaller than the alignment pad.
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  std::vector<float> f(16, -1.0f);
  glReadPixels(0, 0, 3, 2, GL_RED, GL_FLOAT, f.data());  // 12-byte rows → 16
  EXPECT_EQ(f[3], -1.0f);
  EXPECT_FLOAT_EQ(f[4], pixel(0, 1)[0] / 255.0f);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(PixelsTest, PixelsOutsideTheWindowAreLeftUntouched) {
  std::vector<unsigned char> out(4 * 4 * 4, 0xEE);
  glReadPixels(kWidth - 2, -1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 0xEE) << "(x, -1)";
  EXPECT_EQ(out[16], pixel(kWidth - 2, 0)[0]);
  EXPECT_EQ(out[16 + 4 * 2], 0xEE) << "x = width";
  std::vector<unsigned char> far(16, 0xEE);
  glReadPixels(INT32_MAX - 1, INT32_MIN, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, far.data());
  EXPECT_EQ(far, std::vector<unsigned char>(16, 0xEE));
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(PixelsTest, DepthComponent) {
  glClearDepth(0.25);
  glClear(GL_DEPTH_BUFFER_BIT);
  float d[4] = {};
  glReadPixels(1, 1, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  EXPECT_NEAR(d[3], 0.25f, 1e-6f);
  uint16_t u[4] = {};
  glReadPixels(1, 1, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, u);
  EXPECT_EQ(u[0], 16384);
  EXPECT_EQ(error(), GL_NO_ERROR);
  create(OSMESA_RGBA, 0, GL_UNSIGNED_BYTE, 4);
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  EXPECT_EQ(error(), GL_INVALID_OPERATION) << "no depth buffer";
}

TEST_F(PixelsTest, Errors) {
  unsigned char out[64];
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glReadPixels(0, 0, 1, 1, GL_DEPTH_TEST, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_RGBA, out);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, out);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, out);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, out);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glReadBuffer(GL_NONE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glReadBuffer(GL_FRONT);
  std::memset(out, 0xEE, sizeof out);
  context().begin_end.active = true;
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(out[0], 0xEE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // no crash
  EXPECT_EQ(error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl::testing
