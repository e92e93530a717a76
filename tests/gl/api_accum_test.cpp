// glAccum and glClear(GL_ACCUM_BUFFER_BIT) on a real 16×8 OSMesa buffer
// with a 16-bit accumulation buffer: the values Mesa's arithmetic gives
// (the OSMesa probe behind pipeline/accum_buffer.hpp), the errors, the
// scissor box and colour mask, display lists, and bad values (NaN, ±Inf,
// huge) that must neither crash nor write outside the buffers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "gl/context.hpp"
#include "gl/dispatch.hpp"
#include "gl/gl_headers.hpp"

namespace candela::gl::testing {
namespace {

constexpr int kWidth = 16, kHeight = 8;

class AccumTest : public ::testing::Test {
 protected:
  AccumTest() { create(16); }
  ~AccumTest() override { destroy(); }

  void create(int accum_bits) {
    destroy();
    handle = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, accum_bits, nullptr);
    ASSERT_NE(handle, nullptr);
    std::memset(buffer, 0xAB, sizeof buffer);
    ASSERT_TRUE(OSMesaMakeCurrent(handle, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight));
  }
  void destroy() {
    if (handle) OSMesaDestroyContext(handle);
    handle = nullptr;
  }
  void fill(float v) {
    glClearColor(v, v, v, v);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  int red(int x = 0, int y = 0) {
    glFinish();
    return buffer[4 * (y * kWidth + x)];
  }

  OSMesaContext handle = nullptr;
  unsigned char buffer[4 * kWidth * kHeight];
};

TEST_F(AccumTest, ReportsSixteenBitsPerChannel) {
  GLint bits[4] = {};
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
  glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
  EXPECT_EQ(bits[0], 16);
  EXPECT_EQ(bits[3], 16);
}

// The values of the OSMesa probe (llvmpipe, Mesa 22): a colour of 26/255
// loaded × 0.3, accumulated × 0.45, multiplied by 0.77, offset by 0.013.
TEST_F(AccumTest, OperationsGiveMesasValues) {
  fill(0.1f);
  glAccum(GL_LOAD, 0.3f);
  glAccum(GL_ACCUM, 0.45f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(), 19);
  glAccum(GL_MULT, 0.77f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(), 15);
  glAccum(GL_ADD, 0.013f);
  glAccum(GL_RETURN, 1.3f);
  EXPECT_EQ(red(), 24);
  glAccum(GL_RETURN, 0.5f);
  EXPECT_EQ(red(), 9);
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

TEST_F(AccumTest, SumsWrapAsMesasDo) {
  fill(1.0f);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_ACCUM, 1.0f);  // 32767 + 32767 wraps to -2
  glAccum(GL_RETURN, 0.5f);
  EXPECT_EQ(red(), 0);
}

TEST_F(AccumTest, ClearUsesTheClearValueAndTheScissorBox) {
  glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);
  glClearAccum(0, 0, 0, 0);
  glClear(GL_ACCUM_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(0, 0), 0);
  EXPECT_EQ(red(1, 0), 127);  // 16383 / 32767 · 255 = 127.49
  EXPECT_EQ(red(kWidth - 1, kHeight - 1), 127);
}

TEST_F(AccumTest, ReturnWritesThroughTheColorMaskAndScissor) {
  fill(0.0f);
  glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(1, 1, 2, 2);
  glAccum(GL_RETURN, 1.0f);
  glFinish();
  const unsigned char* inside = &buffer[4 * (1 * kWidth + 1)];
  EXPECT_EQ(inside[0], 127);
  EXPECT_EQ(inside[1], 0);
  EXPECT_EQ(inside[2], 127);
  EXPECT_EQ(inside[3], 0);
  EXPECT_EQ(red(0, 0), 0);
  EXPECT_EQ(red(3, 1), 0);
}

TEST_F(AccumTest, BadOperationIsInvalidEnumBeforeTheBufferCheck) {
  glAccum(GL_ACCUM_BUFFER_BIT, 1.0f);
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_ENUM});
  create(0);
  glAccum(GL_RED, 1.0f);
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_ENUM});
  glAccum(GL_LOAD, 1.0f);
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_OPERATION});
  glClear(GL_ACCUM_BUFFER_BIT);  // accepted, nothing to clear (as Mesa)
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
  GLint bits = -1;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  EXPECT_EQ(bits, 0);
}

TEST_F(AccumTest, InsideBeginEndIsInvalidOperation) {
  glBegin(GL_POINTS);
  glAccum(GL_LOAD, 1.0f);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum{GL_INVALID_OPERATION});
}

TEST_F(AccumTest, DisplayListsRecordAccum) {
  fill(1.0f);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  glEndList();
  EXPECT_EQ(red(), 255);  // compiled, not executed
  glCallList(list);
  EXPECT_EQ(red(), 127);  // int16(0.5 · 32767) = 16383, / 32767 · 255 = 127.49
  glDeleteLists(list, 1);
}

TEST_F(AccumTest, NonFiniteAndHugeValuesStayInsideTheBuffer) {
  const float kBad[] = {std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::infinity(),
                        -std::numeric_limits<float>::infinity(),
                        1e30f,
                        -1e30f,
                        3e5f};
  for (float v : kBad) {
    fill(0.6f);
    glAccum(GL_LOAD, v);
    glAccum(GL_ACCUM, v);
    glAccum(GL_MULT, v);
    glAccum(GL_ADD, v);
    glAccum(GL_RETURN, v);
    glClearAccum(v, v, v, v);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
  }
  // NaN loads nothing (0), as cvttss2si's 0x80000000 has zero low bits.
  fill(0.6f);
  glAccum(GL_LOAD, std::numeric_limits<float>::quiet_NaN());
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(), 0);
}

TEST_F(AccumTest, FollowsAResizedBuffer) {
  static unsigned char small[4 * 4 * 4];
  ASSERT_TRUE(OSMesaMakeCurrent(handle, small, GL_UNSIGNED_BYTE, 4, 4));
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glAccum(GL_LOAD, 0.5f);
  ASSERT_TRUE(OSMesaMakeCurrent(handle, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight));
  fill(1.0f);
  glAccum(GL_ACCUM, 0.25f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_LE(red(kWidth - 1, kHeight - 1), 64);  // a new buffer of zeros, plus 0.25
  EXPECT_GE(red(kWidth - 1, kHeight - 1), 63);
}

}  // namespace
}  // namespace candela::gl::testing
