// glPixelTransfer, glPixelMap and the pixel transfer in the pixel commands
// on a real OSMesa context with depth and stencil, for what the
// conformance programs cannot compare because llvmpipe departs from the
// spec there (pixel_maps_state.c, pixel_transfer.c): a non-power-of-two
// I_TO_I map, glGetPixelMapuiv of index maps, glDrawPixels with
// GL_MAP_COLOR (round(c · (size − 1))) and with index shift and offset,
// later depth images, glCopyPixels of depth and stencil, glCopyTexImage2D
// with a transfer, glClearIndex in a display list; and what the spec asks
// of the colour-index state in an RGBA context: rendering unchanged.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

class PixelMapsTest : public OsmesaTest {
 protected:
  PixelMapsTest() {
    destroy();
    handle = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    buffer_bytes = kWidth * kHeight * 4;
    buffer = static_cast<unsigned char*>(std::malloc(buffer_bytes));
    std::memset(buffer, 0, buffer_bytes);
    EXPECT_TRUE(OSMesaMakeCurrent(handle, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }
  std::array<int, 4> rgba(int x, int y) {
    glFinish();
    const unsigned char* p = &buffer[4 * (y * kWidth + x)];
    return {p[0], p[1], p[2], p[3]};
  }
  float depth(int x, int y) {
    GLfloat d = -1;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    return d;
  }
  int stencil(int x, int y) {
    GLubyte s = 0;
    glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    return s;
  }
};

TEST_F(PixelMapsTest, IndexMapsMustBePowersOfTwoIToIIncluded) {
  const GLfloat values[3] = {1, 2, 3};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, values);  // Mesa accepts it; §3.6.3 does not
  EXPECT_EQ(error(), GLenum{GL_INVALID_VALUE});
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, values);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
  EXPECT_EQ(get_integer(GL_PIXEL_MAP_I_TO_I_SIZE), 1);
  EXPECT_EQ(get_integer(GL_PIXEL_MAP_R_TO_R_SIZE), 3);
}

TEST_F(PixelMapsTest, IndexMapsReadBackAsIntegers) {
  const GLfloat values[4] = {7.0f, 65536.5f, -3.0f, 2.6f};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 4, values);
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, values);
  std::array<GLuint, 4> i_to_i{}, s_to_s{};
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_I, i_to_i.data());
  glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, s_to_s.data());
  EXPECT_EQ(i_to_i, (std::array<GLuint, 4>{7, 65536, 0xFFFFFFFDu, 2}));
  EXPECT_EQ(s_to_s, (std::array<GLuint, 4>{7, 65537, 0xFFFFFFFDu, 3}));  // S_TO_S stored rounded
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(PixelMapsTest, BadArgumentsNeitherCrashNorChangeState) {
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, nullptr);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
  EXPECT_EQ(get_integer(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, nullptr);
  glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, nullptr);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, std::numeric_limits<GLsizei>::max(), nullptr);
  EXPECT_EQ(error(), GLenum{GL_INVALID_VALUE});
  const GLfloat nan_values[2] = {std::nanf(""), INFINITY};
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, nan_values);
  std::array<GLfloat, 2> g{};
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, g.data());
  EXPECT_EQ(g, (std::array<GLfloat, 2>{0.0f, 1.0f}));
  glPixelTransferf(GL_INDEX_SHIFT, std::nanf(""));
  EXPECT_EQ(get_integer(GL_INDEX_SHIFT), 0);
  glPixelTransferf(GL_INDEX_OFFSET, 1e20f);
  EXPECT_EQ(get_integer(GL_INDEX_OFFSET), std::numeric_limits<GLint>::max());
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(PixelMapsTest, PixelModeBitRestoresTheTransferButNotTheMaps) {
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferf(GL_RED_SCALE, 4.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  const GLfloat two[2] = {0.5f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, two);
  glPopAttrib();
  EXPECT_EQ(get_float(GL_RED_SCALE), 1.0f);
  EXPECT_EQ(get_integer(GL_MAP_COLOR), GL_FALSE);
  EXPECT_EQ(get_integer(GL_PIXEL_MAP_R_TO_R_SIZE), 2);  // table 6.20: no attribute group
}

TEST_F(PixelMapsTest, DrawPixelsLooksColoursUpAtTheRoundedIndex) {
  const GLfloat map[3] = {0.0f, 0.5f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, map);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  // 63/255 · 2 = 0.494 → entry 0; 64/255 · 2 = 0.502 → entry 1; 192 → 1.506 → 2.
  const GLubyte pixels[12] = {63, 0, 0, 255, 64, 0, 0, 255, 192, 0, 0, 255};
  glRasterPos2f(-1, -1);
  glDrawPixels(3, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  EXPECT_EQ(rgba(0, 0)[0], 0);
  EXPECT_EQ(rgba(1, 0)[0], 128);
  EXPECT_EQ(rgba(2, 0)[0], 255);
  // The G, B and A maps are the initial one-entry 0 maps.
  EXPECT_EQ(rgba(1, 0)[3], 0);
}

TEST_F(PixelMapsTest, DrawPixelsShiftsAndOffsetsColourIndices) {
  GLfloat red[8];
  for (int i = 0; i < 8; ++i) red[i] = static_cast<float>(i) / 7.0f;
  const GLfloat one = 1.0f;
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, red);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, &one);
  glPixelTransferi(GL_INDEX_SHIFT, 1);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  glPixelTransferf(GL_RED_SCALE, 0.0f);  // no RGBA scale for indices
  const GLubyte indices[3] = {0, 1, 5};  // → 1, 3, 11 & 7 = 3
  glRasterPos2f(-1, -1);
  glDrawPixels(3, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{36, 0, 0, 255}));   // 1/7
  EXPECT_EQ(rgba(1, 0), (std::array<int, 4>{109, 0, 0, 255}));  // 3/7
  EXPECT_EQ(rgba(2, 0), (std::array<int, 4>{109, 0, 0, 255}));
}

TEST_F(PixelMapsTest, EveryDepthImageMeetsTheStateOfItsDraw) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  const GLfloat d = 0.5f;
  glRasterPos2f(-1, -1);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
  EXPECT_FLOAT_EQ(depth(0, 0), 0.5f);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.1f);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);  // llvmpipe keeps the first's state
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
  EXPECT_NEAR(depth(0, 0), 0.35f, 1e-6f);
}

TEST_F(PixelMapsTest, CopyPixelsTransfersDepthAndStencilOnce) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  const GLfloat d = 0.5f;
  const GLubyte s = 3;
  glWindowPos2i(0, 0);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.1f);
  const GLuint map[4] = {10, 20, 30, 40};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 4, map);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glPixelTransferi(GL_INDEX_OFFSET, 2);  // 3 + 2 = 5 → 5 & 3 = 1 → 20
  glWindowPos2i(1, 0);
  glCopyPixels(0, 0, 1, 1, GL_DEPTH);
  glCopyPixels(0, 0, 1, 1, GL_STENCIL);
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
  glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  EXPECT_NEAR(depth(1, 0), 0.35f, 1e-6f);
  EXPECT_EQ(stencil(1, 0), 20);
  EXPECT_EQ(stencil(0, 0), 3);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(PixelMapsTest, CopyTexImageGoesThroughTheTransfer) {
  const GLubyte pixels[8] = {200, 100, 50, 255, 10, 20, 30, 40};
  glWindowPos2i(0, 0);
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 1, 0);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 0, 0, 1, 1);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  std::array<GLubyte, 8> texels{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(texels, (std::array<GLubyte, 8>{100, 164, 50, 255, 100, 164, 50, 255}));
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(PixelMapsTest, ListsRunImagesUnderTheStateOfTheirExecution) {
  const GLubyte pixel[4] = {200, 100, 50, 255};
  const GLuint list = glGenLists(1);
  glPixelTransferf(GL_RED_SCALE, 0.0f);  // compile time: not the state that applies
  glNewList(list, GL_COMPILE);
  glRasterPos2f(-1, -1);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glEndList();
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glCallList(list);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{100, 100, 50, 255}));
  std::array<GLubyte, 4> texel{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel.data());
  EXPECT_EQ(texel, (std::array<GLubyte, 4>{100, 100, 50, 255}));
  glCallList(list);  // the list's image is unchanged by the first run
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{200, 100, 50, 255}));
  glDeleteLists(list, 1);
}

TEST_F(PixelMapsTest, StencilReadsSwapBytesAndBitmaps) {
  const GLubyte s[4] = {1, 0, 200, 0};
  glWindowPos2i(0, 0);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  std::array<GLushort, 4> shorts{};
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, shorts.data());
  EXPECT_EQ(shorts, (std::array<GLushort, 4>{0x0100, 0, 0xC800, 0}));
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  GLubyte bits = 0xFF;
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_BITMAP, &bits);
  EXPECT_EQ(bits, 0x05);  // pixels 0 and 2, least significant bit first
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_BITMAP, &bits);
  EXPECT_EQ(bits, 0xA0);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(PixelMapsTest, ClearIndexInAListKeepsItsValue) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glClearIndex(9.75f);  // Mesa replays the float's bits as an integer
  glEndList();
  glCallList(list);
  EXPECT_EQ(get_float(GL_INDEX_CLEAR_VALUE), 9.0f);
  glDeleteLists(list, 1);
}

TEST_F(PixelMapsTest, ColourIndexStateLeavesRgbaRenderingAlone) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::array<int, 4> cleared = rgba(3, 3);
  glClearIndex(5.0f);
  glIndexMask(0);
  glIndexf(3.0f);
  const GLfloat indices[3] = {1, 2, 3};
  glIndexPointer(GL_FLOAT, 0, indices);
  glEnableClientState(GL_INDEX_ARRAY);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(rgba(3, 3), cleared);
  const GLfloat vertices[6] = {-1, -1, 1, -1, -1, 1};
  glVertexPointer(2, GL_FLOAT, 0, vertices);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor4f(1, 0, 0, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(rgba(1, 1), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

}  // namespace
}  // namespace candela::gl::testing
