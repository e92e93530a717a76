// Per-fragment state setters and glClear into every OSMesa layout, with
// the scissor box, the colour mask, OSMESA_Y_UP and OSMESA_ROW_LENGTH.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include "gl/draw_state_builder.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using FragmentTest = OsmesaTest;

TEST_F(FragmentTest, SettersStoreAndQuery) {
  glDepthFunc(GL_GEQUAL);
  EXPECT_EQ(get_integer(GL_DEPTH_FUNC), GL_GEQUAL);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  GLboolean mask[4];
  glGetBooleanv(GL_COLOR_WRITEMASK, mask);
  EXPECT_EQ(mask[1], GL_FALSE);
  EXPECT_EQ(mask[2], GL_TRUE);
  glScissor(-3, 2, 100000, 5);
  GLint box[4];
  glGetIntegerv(GL_SCISSOR_BOX, box);
  EXPECT_EQ(box[0], -3);
  EXPECT_EQ(box[2], 100000);
  glClearDepth(7.0);
  EXPECT_EQ(get_float(GL_DEPTH_CLEAR_VALUE), 1.0f);
  glClearDepth(0.25);
  EXPECT_EQ(get_float(GL_DEPTH_CLEAR_VALUE), 0.25f);
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_FRONT_LEFT);
  EXPECT_EQ(get_integer(GL_DRAW_BUFFER), GL_BACK);
  EXPECT_EQ(get_integer(GL_READ_BUFFER), GL_FRONT_LEFT);
  EXPECT_EQ(error(), GL_NO_ERROR);

  glEnable(GL_SCISSOR_TEST);
  glScissor(INT32_MAX - 1, 0, INT32_MAX, 5);
  pipeline::DrawState d = make_draw_state(context());
  EXPECT_EQ(d.scissor.x_end, INT32_MAX) << "x + width saturates";
  glDrawBuffer(GL_NONE);
  d = make_draw_state(context());
  EXPECT_EQ(d.color_mask, (std::array<bool, 4>{false, false, false, false}));
}

TEST_F(FragmentTest, StencilAndAccumClearValues) {
  glClearStencil(300);
  EXPECT_EQ(get_integer(GL_STENCIL_CLEAR_VALUE), 300);  // as given, as Mesa
  glClearAccum(2, -3, 0.5f, 0);
  GLfloat f[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, f);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_EQ(f[1], -1.0f);
  EXPECT_EQ(f[2], 0.5f);
}

TEST_F(FragmentTest, Errors) {
  glDepthFunc(GL_NEVER - 1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glDepthFunc(GL_ALWAYS + 1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glScissor(0, 0, -1, 1);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glClear(0x100000);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glClear(GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);  // accepted, nothing to clear yet
  EXPECT_EQ(error(), GL_NO_ERROR);
  glDrawBuffer(GL_AUX0);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glDrawBuffer(GL_RIGHT);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glDrawBuffer(GL_RGBA);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glReadBuffer(GL_BACK_RIGHT);
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_integer(GL_DRAW_BUFFER), GL_FRONT);
  std::vector<unsigned char> before(buffer, buffer + buffer_bytes);
  context().begin_end.active = true;
  glClear(GL_COLOR_BUFFER_BIT);
  glDepthMask(GL_FALSE);
  glClearColor(1, 1, 1, 1);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(std::vector<unsigned char>(buffer, buffer + buffer_bytes), before);
  EXPECT_EQ(get_integer(GL_DEPTH_WRITEMASK), 1);
}

struct Layout {
  GLenum format, type;
  size_t bytes;
  std::array<int, 4> channel_of_byte;  // RGBA index per byte, -1 for none (byte formats)
};

// Expected memory of one pixel after a masked clear of `color` over `old`.
std::vector<unsigned char> expected_pixel(const Layout& l, const unsigned char* old, Vec4 color,
                                          std::array<bool, 4> mask) {
  std::vector<unsigned char> p(old, old + l.bytes);
  if (l.type == GL_FLOAT) {
    for (int c = 0; c < 4; ++c)
      if (mask[static_cast<size_t>(c)]) std::memcpy(&p[static_cast<size_t>(4 * c)], &color[c], 4);
  } else if (l.type == GL_UNSIGNED_SHORT_5_6_5) {
    uint16_t v;
    std::memcpy(&v, old, 2);
    auto q = [](float f, int max) { return static_cast<uint16_t>(std::lround(f * max)); };
    if (mask[0]) v = static_cast<uint16_t>((v & ~0xF800) | q(color.x, 31) << 11);
    if (mask[1]) v = static_cast<uint16_t>((v & ~0x07E0) | q(color.y, 63) << 5);
    if (mask[2]) v = static_cast<uint16_t>((v & ~0x001F) | q(color.z, 31));
    std::memcpy(p.data(), &v, 2);
  } else {
    for (size_t b = 0; b < l.bytes; ++b) {
      int c = l.channel_of_byte[b];
      if (c >= 0 && mask[static_cast<size_t>(c)])
        p[b] = static_cast<unsigned char>(std::lround(color[c] * 255.0f));
    }
  }
  return p;
}

TEST_F(FragmentTest, ClearHonoursScissorMaskYUpAndRowLengthInEveryFormat) {
  const Layout layouts[] = {
      {OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, {0, 1, 2, 3}},
      {OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, {2, 1, 0, 3}},
      {OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, {3, 0, 1, 2}},
      {OSMESA_RGB, GL_UNSIGNED_BYTE, 3, {0, 1, 2, -1}},
      {OSMESA_BGR, GL_UNSIGNED_BYTE, 3, {2, 1, 0, -1}},
      {OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2, {}},
      {OSMESA_RGBA, GL_FLOAT, 16, {}},
  };
  const Vec4 color{1.0f, 0.5f, 0.25f, 0.75f};
  const std::array<bool, 4> mask{true, false, true, true};
  constexpr int kRowLength = 11;
  for (const Layout& l : layouts) {
    for (bool y_up : {true, false}) {
      create(l.format, 16, l.type, l.bytes);
      // Rows of kRowLength pixels: reallocate the buffer that big.
      std::vector<unsigned char> memory(kRowLength * kHeight * l.bytes);
      for (size_t i = 0; i < memory.size(); ++i) memory[i] = static_cast<unsigned char>(i * 7);
      std::vector<unsigned char> initial = memory;
      ASSERT_TRUE(OSMesaMakeCurrent(handle, memory.data(), l.type, kWidth / 2, kHeight));
      OSMesaPixelStore(OSMESA_ROW_LENGTH, kRowLength);
      OSMesaPixelStore(OSMESA_Y_UP, y_up);
      glClearColor(color.x, color.y, color.z, color.w);
      glColorMask(mask[0], mask[1], mask[2], mask[3]);
      glEnable(GL_SCISSOR_TEST);
      glScissor(1, 2, 5, 100);  // x 1..5, y 2..top
      glClearDepth(0.0);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glFinish();
      ASSERT_EQ(error(), GL_NO_ERROR);
      for (int row = 0; row < kHeight; ++row)
        for (int column = 0; column < kRowLength; ++column) {
          int y = y_up ? row : kHeight - 1 - row;
          size_t offset = (static_cast<size_t>(row) * kRowLength + column) * l.bytes;
          bool inside = column >= 1 && column < 6 && column < kWidth / 2 && y >= 2;
          std::vector<unsigned char> expected =
              inside ? expected_pixel(l, &initial[offset], color, mask)
                     : std::vector<unsigned char>(&initial[offset], &initial[offset] + l.bytes);
          ASSERT_EQ(std::vector<unsigned char>(&memory[offset], &memory[offset] + l.bytes),
                    expected)
              << "format " << l.format << " type " << l.type << " y_up " << y_up << " at ("
              << column << ", " << y << ")";
        }
      // Depth cleared inside the scissor box only.
      const pipeline::DepthTarget& depth = context().framebuffer.depth;
      EXPECT_EQ(depth.values[static_cast<size_t>(2 * depth.width + 1)], 0u);
      EXPECT_EQ(depth.values[0], 0xFFFFu);
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    }
  }
}

TEST_F(FragmentTest, FloatBuffersClearToTheUnclampedColourAsMesa) {
  create(OSMESA_RGBA, 16, GL_FLOAT, 16);
  glClearColor(2, -1, 0.5f, NAN);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  float pixel[4];
  std::memcpy(pixel, buffer, sizeof pixel);
  EXPECT_EQ(pixel[0], 2.0f);
  EXPECT_EQ(pixel[1], -1.0f);
  EXPECT_EQ(pixel[3], 0.0f) << "NaN is stored as 0";
  GLfloat reported[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, reported);
  EXPECT_EQ(reported[0], 1.0f);
  EXPECT_EQ(reported[1], 0.0f);
  create(OSMESA_RGBA, 16, GL_UNSIGNED_BYTE, 4);
  glClearColor(2, -1, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(buffer[0], 255);
  EXPECT_EQ(buffer[1], 0);
}

TEST_F(FragmentTest, ClearDepthValueAndDepthMask) {
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  const pipeline::DepthTarget& depth = context().framebuffer.depth;
  EXPECT_EQ(depth.values[0], 8388608u);  // 0.5 · (2^24 − 1), rounded
  glDepthMask(GL_FALSE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  EXPECT_EQ(depth.values[0], 8388608u);
  glDrawBuffer(GL_NONE);
  std::vector<unsigned char> before(buffer, buffer + buffer_bytes);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(std::vector<unsigned char>(buffer, buffer + buffer_bytes), before);
}

}  // namespace
}  // namespace candela::gl::testing
