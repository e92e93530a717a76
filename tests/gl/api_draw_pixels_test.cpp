// glDrawPixels, glCopyPixels and glPixelZoom on a real 16×8 OSMesa buffer:
// placement at the rounded raster position, the conversions of the OSMesa
// probe (llvmpipe) for each type, unpack modes, zoom, depth images, display
// lists holding the pixels of compile time, and bad input (NaN zoom, huge
// positions and sizes, NULL, inside glBegin) that must neither crash nor
// write outside the buffer.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

class DrawPixelsTest : public OsmesaTest {
 protected:
  DrawPixelsTest() {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  const unsigned char* pixel(int x, int y) {
    glFinish();
    return &buffer[4 * (y * kWidth + x)];
  }
  int red(int x, int y) { return pixel(x, y)[0]; }
  std::array<int, 4> rgba(int x, int y) {
    const unsigned char* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
  int count_nonzero_red() {
    glFinish();
    int n = 0;
    for (int i = 0; i < kWidth * kHeight; ++i) n += buffer[4 * i] != 0;
    return n;
  }
};

// A 4×3 luminance ramp, bottom row first: 16, 21, 26, …
std::array<GLubyte, 12> ramp() {
  std::array<GLubyte, 12> image{};
  for (int i = 0; i < 12; ++i) image[static_cast<size_t>(i)] = static_cast<GLubyte>(16 + 5 * i);
  return image;
}

TEST_F(DrawPixelsTest, StartsAtTheRasterPositionRoundedHalfUp) {
  const auto image = ramp();
  glWindowPos2f(2.3f, 1.0f);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(2, 1), 16);
  EXPECT_EQ(red(5, 3), 16 + 5 * 11);
  EXPECT_EQ(count_nonzero_red(), 12);
  glClear(GL_COLOR_BUFFER_BIT);
  glWindowPos2f(2.5f, 1.0f);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(2, 1), 0);
  EXPECT_EQ(red(3, 1), 16);
  // Rounded exactly (0.49999997 + 0.5 would be 1 in float): pixel 0, as Mesa.
  glClear(GL_COLOR_BUFFER_BIT);
  glWindowPos2f(0.49999997f, 0.0f);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(0, 0), 16);
}

// The values Mesa gives (OSMesa probe, read back as RGBA bytes).
TEST_F(DrawPixelsTest, ConvertsEachTypeAsMesa) {
  glWindowPos2i(0, 0);
  const GLbyte bytes[4] = {-128, -1, 64, 127};
  glDrawPixels(1, 1, GL_RGBA, GL_BYTE, bytes);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 0, 129, 255}));
  const GLfloat floats[4] = {-0.5f, 0.25f, 1.5f, 0.5f};
  glDrawPixels(1, 1, GL_RGBA, GL_FLOAT, floats);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 64, 255, 128}));
  const GLushort shorts[4] = {0, 0x8000, 0x1234, 0xFFFF};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT, shorts);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 128, 18, 255}));
  const GLint ints[4] = {-5, 0x40000000, 0x12345678, 0x7FFFFFFF};
  glDrawPixels(1, 1, GL_RGBA, GL_INT, ints);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 128, 36, 255}));
  const GLubyte packed332 = 0xA5;
  glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, &packed332);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{182, 36, 85, 255}));
  const GLuint packed1010102 = 0x12345678;
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &packed1010102);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{18, 209, 103, 0}));
  const GLuint packed8888 = 0x11223344;
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &packed8888);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0x44, 0x33, 0x22, 0x11}));
}

TEST_F(DrawPixelsTest, FillsMissingComponentsAsTheSpecSays) {
  glWindowPos2i(0, 0);
  const GLubyte data[4] = {10, 20, 30, 40};
  glDrawPixels(1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 0, 0, 10}));
  glDrawPixels(1, 1, GL_GREEN, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{0, 10, 0, 255}));
  glDrawPixels(1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{10, 10, 10, 20}));
  glDrawPixels(1, 1, GL_BGRA, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{30, 20, 10, 40}));
}

TEST_F(DrawPixelsTest, HonoursUnpackModes) {
  // A 2×2 window into an 8-pixel-wide image, skipping 1 row and 3 pixels,
  // with swapped bytes of 16-bit luminance.
  std::vector<GLushort> image(8 * 4, 0);
  image[1 * 8 + 3] = 0x00FF;  // after the swap 0xFF00: 255 · 0xFF00 / 0xFFFF = 254
  image[2 * 8 + 4] = 0xFFFF;
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 8);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glWindowPos2i(5, 5);
  glDrawPixels(2, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT, image.data());
  EXPECT_EQ(red(5, 5), 254);
  EXPECT_EQ(red(6, 6), 255);
  EXPECT_EQ(red(6, 5), 0);
  EXPECT_EQ(count_nonzero_red(), 2);
}

// The spec pads rows to the alignment whatever the row length (§3.6.4);
// Mesa's glDrawPixels does so only with GL_UNPACK_ROW_LENGTH set.
TEST_F(DrawPixelsTest, PadsRowsToTheAlignmentWithoutARowLength) {
  std::array<GLubyte, 16> image{};
  for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<GLubyte>(10 + i);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(0, 1), 14);  // the second row starts at byte 4, not 3
  EXPECT_EQ(red(2, 1), 16);
}

TEST_F(DrawPixelsTest, ZoomStretchesAndMirrors) {
  const auto image = ramp();
  glWindowPos2i(6, 3);
  glPixelZoom(2, 1);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(6, 3), 16);
  EXPECT_EQ(red(7, 3), 16);
  EXPECT_EQ(red(8, 3), 21);
  EXPECT_EQ(red(13, 5), 16 + 5 * 11);
  EXPECT_EQ(count_nonzero_red(), 24);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(-1, -2);  // columns to the left of x = 6, rows below y = 3
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(red(5, 2), 16);
  EXPECT_EQ(red(5, 1), 16);
  EXPECT_EQ(red(2, 2), 31);
  EXPECT_EQ(red(5, 0), 36);  // row 1, whose second copy would be at y = -1
  EXPECT_EQ(count_nonzero_red(), 12);
  GLfloat zoom[2];
  glGetFloatv(GL_ZOOM_X, &zoom[0]);
  glGetFloatv(GL_ZOOM_Y, &zoom[1]);
  EXPECT_EQ(zoom[0], -1.0f);
  EXPECT_EQ(zoom[1], -2.0f);
}

// Image column n covers the centres c with n <= (c - x) / zx < n + 1
// (zx > 0) or n < (c - x) / zx <= n + 1 (zx < 0), rows likewise; pixels
// whose centre lies within 0.01 of an edge (a tie the spec leaves open)
// are not checked.
int reference_index(double centre, double origin, double zoom, int count, bool& near_edge) {
  const double t = (centre - origin) / zoom;
  near_edge = std::fabs(t - std::round(t)) * std::fabs(zoom) < 0.01;
  const double n = zoom > 0 ? std::floor(t) : std::ceil(t) - 1;
  return n >= 0 && n < count ? static_cast<int>(n) : -1;
}

TEST_F(DrawPixelsTest, ZoomedPixelsMatchABruteForceReference) {
  std::mt19937 rng(91213);
  std::uniform_real_distribution<float> magnitude(0.3f, 3.5f);
  std::uniform_int_distribution<int> position(-6, 20), sign(0, 1);
  constexpr int kColumns = 5, kRows = 4;
  std::array<GLubyte, kColumns * kRows> image{};
  for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<GLubyte>(20 + 10 * i);
  for (int round = 0; round < 300; ++round) {
    const float zx = magnitude(rng) * (sign(rng) ? 1.0f : -1.0f);
    const float zy = magnitude(rng) * (sign(rng) ? 1.0f : -1.0f);
    const int x = position(rng), y = position(rng) / 2;
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelZoom(zx, zy);
    glWindowPos2i(x, y);
    glDrawPixels(kColumns, kRows, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
    glFinish();
    for (int py = 0; py < kHeight; ++py)
      for (int px = 0; px < kWidth; ++px) {
        bool near_x = false, near_y = false;
        const int n = reference_index(px + 0.5, x, zx, kColumns, near_x);
        const int m = reference_index(py + 0.5, y, zy, kRows, near_y);
        if (near_x || near_y) continue;
        const int expected = n < 0 || m < 0 ? 0 : image[static_cast<size_t>(m * kColumns + n)];
        ASSERT_EQ(buffer[4 * (py * kWidth + px)], expected)
            << "zoom " << zx << ", " << zy << " at " << x << ", " << y << ": pixel " << px << ", "
            << py;
      }
  }
}

TEST_F(DrawPixelsTest, DepthImagesWriteDepthInTheRasterColour) {
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 0, 0);
  glWindowPos2i(0, 0);
  const GLfloat depths[2] = {0.25f, 0.75f};
  glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  GLfloat read[2] = {};
  glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, read);
  EXPECT_NEAR(read[0], 0.25f, 1e-6f);
  EXPECT_NEAR(read[1], 0.75f, 1e-6f);
  EXPECT_EQ(rgba(0, 0), (std::array<int, 4>{255, 0, 0, 255}));
  // A colour image at depth 0.5 passes GL_LESS only over the second pixel.
  glWindowPos3f(0, 0, 0.5f);
  const GLubyte green[8] = {0, 255, 0, 255, 0, 255, 0, 255};
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
  EXPECT_EQ(red(0, 0), 255);
  EXPECT_EQ(rgba(1, 0), (std::array<int, 4>{0, 255, 0, 255}));
}

// The raster position's eye distance is the fog coordinate of the image's
// fragments (spec §3.10), as for bitmaps; Mesa does not fog them.
TEST_F(DrawPixelsTest, FragmentsAreFoggedByTheRasterDistance) {
  const GLfloat fog_color[4] = {0.0f, 1.0f, 0.0f, 1.0f};
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 4.0f);
  glFogfv(GL_FOG_COLOR, fog_color);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-8, 8, -4, 4, -10, 10);
  glRasterPos3f(0, 0, -3);  // eye distance 3: fog factor (4 − 3) / 4
  const GLubyte white[4] = {255, 255, 255, 255};
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  const auto p = rgba(8, 4);
  EXPECT_NEAR(p[0], 64, 1);
  EXPECT_NEAR(p[1], 255, 1);
  EXPECT_NEAR(p[2], 64, 1);
}

TEST_F(DrawPixelsTest, ErrorsAsMesa) {
  const GLubyte data[16] = {};
  glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_VALUE});
  glDrawPixels(1, 1, GL_RGBA + 100, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_ENUM});
  glDrawPixels(1, 1, GL_RGBA, GL_RGBA, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_ENUM});
  glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_ENUM});
  glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
  glBegin(GL_POINTS);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
  glPixelZoom(2, 2);
  glCopyPixels(0, 0, 1, 1, GL_COLOR);
  glEnd();
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
  EXPECT_EQ(get_float(GL_ZOOM_X), 1.0f);
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(error(), GLenum{GL_INVALID_VALUE});
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(error(), GLenum{GL_INVALID_ENUM});
  glCopyPixels(0, 0, 1, 1, GL_STENCIL);  // this context has no stencil buffer
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
  create(OSMESA_RGBA, 0, GL_UNSIGNED_BYTE, 4);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, data);
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
  glCopyPixels(0, 0, 1, 1, GL_DEPTH);
  EXPECT_EQ(error(), GLenum{GL_INVALID_OPERATION});
}

TEST_F(DrawPixelsTest, BadInputDrawsNothingAndStaysInsideTheBuffer) {
  const auto image = ramp();
  const float kNan = std::numeric_limits<float>::quiet_NaN();
  const float kInf = std::numeric_limits<float>::infinity();
  const float zooms[][2] = {{kNan, 1}, {1, kNan}, {kInf, 1}, {0, 1}, {1, -kInf}};
  glWindowPos2i(3, 3);
  for (const auto& z : zooms) {
    glPixelZoom(z[0], z[1]);
    glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
  }
  EXPECT_EQ(count_nonzero_red(), 0);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
  // Huge zoom and positions: cut to the buffer, never a huge coordinate.
  glPixelZoom(1e30f, 1e30f);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(count_nonzero_red(), kWidth * kHeight - 3 * kWidth - 3 * (kHeight - 3));
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(1, 1);
  for (float p : {1e30f, -1e30f, 3e9f, -3e9f}) {
    glWindowPos2f(p, 2);
    glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
    glWindowPos2f(2, p);
    glCopyPixels(0, 0, kWidth, kHeight, GL_COLOR);
  }
  EXPECT_EQ(count_nonzero_red(), 0);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, nullptr);  // Mesa: GL_OUT_OF_MEMORY
  EXPECT_EQ(count_nonzero_red(), 0);
  glDrawPixels(1 << 16, 1 << 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  EXPECT_EQ(error(), GLenum{GL_OUT_OF_MEMORY});
  glCopyPixels(INT32_MAX - 2, INT32_MIN, INT32_MAX, INT32_MAX, GL_COLOR);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(DrawPixelsTest, DisplayListsHoldThePixelsOfCompileTime) {
  std::array<GLubyte, 4> image{200, 200, 200, 200};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawPixels(2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  glEndList();
  image.fill(7);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);  // unpack modes of compile time too
  glWindowPos2i(1, 1);
  EXPECT_EQ(count_nonzero_red(), 0);
  glCallList(list);
  EXPECT_EQ(red(1, 1), 200);
  EXPECT_EQ(red(2, 2), 200);
  EXPECT_EQ(count_nonzero_red(), 4);
  glDeleteLists(list, 1);
}

TEST_F(DrawPixelsTest, CopyPixelsCopiesOverlappingAndClippedRectangles) {
  const auto image = ramp();
  glWindowPos2i(0, 0);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  glWindowPos2i(2, 1);  // overlaps its source: read before written
  glCopyPixels(0, 0, 4, 3, GL_COLOR);
  EXPECT_EQ(red(2, 1), 16);
  EXPECT_EQ(red(5, 3), 16 + 5 * 11);
  EXPECT_EQ(red(0, 0), 16);
  // A source partly left of the buffer: only its inside pixels arrive.
  glClear(GL_COLOR_BUFFER_BIT);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, image.data());
  glWindowPos2i(10, 4);
  glCopyPixels(-2, 0, 4, 1, GL_COLOR);
  EXPECT_EQ(red(10, 4), 0);
  EXPECT_EQ(red(12, 4), 16);
  EXPECT_EQ(red(13, 4), 21);
  EXPECT_EQ(count_nonzero_red(), 12 + 2);
}

TEST_F(DrawPixelsTest, CopyPixelsCopiesDepth) {
  glEnable(GL_DEPTH_TEST);  // else the depth buffer is not written (§4.1.6)
  glDepthFunc(GL_ALWAYS);
  glWindowPos2i(0, 0);
  const GLfloat depths[2] = {0.25f, 0.75f};
  glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
  glWindowPos2i(4, 4);
  glPixelZoom(1, 2);
  glCopyPixels(0, 0, 2, 1, GL_DEPTH);
  GLfloat read[2] = {};
  glReadPixels(5, 4, 1, 2, GL_DEPTH_COMPONENT, GL_FLOAT, read);
  EXPECT_NEAR(read[0], 0.75f, 1e-6f);
  EXPECT_NEAR(read[1], 0.75f, 1e-6f);
}

// Stencil indices reach the stencil buffer through the scissor and the
// write mask (not the stencil or depth test); read back with the stencil
// test drawing a full-screen rectangle where the stencil equals 5.
TEST_F(DrawPixelsTest, StencilIndicesWriteTheStencilBuffer) {
  destroy();
  handle = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  buffer_bytes = 4 * kWidth * kHeight;
  buffer = static_cast<unsigned char*>(std::calloc(buffer_bytes, 1));
  ASSERT_TRUE(OSMesaMakeCurrent(handle, buffer, GL_UNSIGNED_BYTE, kWidth, kHeight));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xFF);  // does not apply to stencil images
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 6, kHeight);
  const GLshort indices[4] = {5, 5 + 256, -251, 6};  // 5, 5 and 5 in 8 bits, then 6
  glWindowPos2i(3, 1);
  glPixelZoom(1, 2);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_SHORT, indices);
  glPixelZoom(1, 1);
  glDisable(GL_SCISSOR_TEST);
  glWindowPos2i(0, 0);
  glStencilMask(0x0F);
  glCopyPixels(3, 1, 1, 1, GL_STENCIL);  // 5 into the low bits of pixel (0, 0)
  glStencilFunc(GL_EQUAL, 5, 0xFF);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);  // the whole buffer (identity matrices)
  EXPECT_EQ(red(0, 0), 255);
  EXPECT_EQ(red(3, 1), 255);
  EXPECT_EQ(red(5, 2), 255);
  EXPECT_EQ(red(6, 1), 0);  // cut by the scissor box
  EXPECT_EQ(red(3, 3), 0);
  EXPECT_EQ(count_nonzero_red(), 1 + 3 * 2);
  EXPECT_EQ(error(), GLenum{GL_NO_ERROR});
}

TEST_F(DrawPixelsTest, PixelZoomIsPartOfThePixelModeAttributes) {
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelZoom(3, -0.5f);
  EXPECT_EQ(get_float(GL_ZOOM_Y), -0.5f);
  glPopAttrib();
  EXPECT_EQ(get_float(GL_ZOOM_X), 1.0f);
  EXPECT_EQ(get_float(GL_ZOOM_Y), 1.0f);
}

}  // namespace
}  // namespace candela::gl::testing
