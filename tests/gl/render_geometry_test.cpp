// End to end through OSMesa and the pipeline: the same geometry sent by
// glBegin/glEnd, glDrawArrays, glDrawElements, glInterleavedArrays,
// glArrayElement and display lists gives the same image, pixel for pixel;
// and the coverage of a flat triangle and a glRect equals llvmpipe's.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "gl/gl_headers.hpp"

namespace {

constexpr int kWidth = 64, kHeight = 48;

struct Vertex {
  GLfloat x, y;
  GLubyte r, g, b, a;
};
constexpr Vertex kTriangle[3] = {
    {-0.8f, -0.7f, 255, 0, 0, 255}, {0.9f, -0.2f, 0, 255, 0, 255}, {-0.1f, 0.85f, 0, 0, 255, 255}};

class RenderGeometryTest : public ::testing::Test {
 protected:
  RenderGeometryTest() {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    buffer_.resize(kWidth * kHeight * 4);
    EXPECT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
  }
  ~RenderGeometryTest() override { OSMesaDestroyContext(context_); }

  // Clears, runs `draw`, and reads the image back (glReadPixels after glFinish).
  template <class Draw>
  std::vector<GLubyte> render(Draw draw) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    draw();
    glFinish();
    std::vector<GLubyte> pixels(kWidth * kHeight * 4);
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return pixels;
  }

  static int lit_pixels(const std::vector<GLubyte>& pixels) {
    int count = 0;
    for (size_t i = 0; i < pixels.size(); i += 4)
      count += (pixels[i] | pixels[i + 1] | pixels[i + 2]) != 0;
    return count;
  }

  OSMesaContext context_ = nullptr;
  std::vector<GLubyte> buffer_;
};

void immediate_triangle() {
  glBegin(GL_TRIANGLES);
  for (const Vertex& v : kTriangle) {
    glColor4ub(v.r, v.g, v.b, v.a);
    glVertex2f(v.x, v.y);
  }
  glEnd();
}

void set_arrays() {
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &kTriangle[0].x);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &kTriangle[0].r);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
}

TEST_F(RenderGeometryTest, EveryWayToSendATriangleGivesTheSameImage) {
  const std::vector<GLubyte> immediate = render(immediate_triangle);
  const int lit = lit_pixels(immediate);
  EXPECT_GT(lit, 600);               // the triangle is drawn …
  EXPECT_LT(lit, kWidth * kHeight);  // … and not everything

  const auto draw_arrays = render([] {
    set_arrays();
    glDrawArrays(GL_TRIANGLES, 0, 3);
  });
  EXPECT_EQ(draw_arrays, immediate);

  const auto draw_elements = render([] {
    set_arrays();
    const GLushort indices[3] = {0, 1, 2};
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, indices);
  });
  EXPECT_EQ(draw_elements, immediate);

  const auto array_elements = render([] {
    set_arrays();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; ++i) glArrayElement(i);
    glEnd();
  });
  EXPECT_EQ(array_elements, immediate);

  const auto interleaved = render([] {
    // GL_C4UB_V2F is exactly the Vertex layout, colour first: rebuild it so.
    struct C4ubV2f {
      GLubyte r, g, b, a;
      GLfloat x, y;
    } data[3];
    for (int i = 0; i < 3; ++i)
      data[i] = {kTriangle[i].r, kTriangle[i].g, kTriangle[i].b,
                 kTriangle[i].a, kTriangle[i].x, kTriangle[i].y};
    glInterleavedArrays(GL_C4UB_V2F, 0, data);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  });
  EXPECT_EQ(interleaved, immediate);

  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  immediate_triangle();
  glEndList();
  EXPECT_EQ(render([&] { glCallList(list); }), immediate);

  glNewList(list + 1, GL_COMPILE);
  set_arrays();  // client state: executed now, not recorded
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEndList();
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  EXPECT_EQ(render([&] { glCallList(list + 1); }), immediate);

  std::vector<GLubyte> compile_and_execute = render([&] {
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    immediate_triangle();
    glEndList();
  });
  EXPECT_EQ(compile_and_execute, immediate);
}

TEST_F(RenderGeometryTest, FlatTriangleAndRectCoverWhatLlvmpipeCovers) {
  const auto pixels = render([] {
    glColor3ub(200, 100, 50);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8f, -0.7f);
    glVertex2f(0.9f, -0.2f);
    glVertex2f(-0.1f, 0.85f);
    glEnd();
    glRectf(0.3f, 0.4f, 0.75f, 0.9f);
  });
  // llvmpipe (probe: the same calls on a 64×48 RGBA OSMesa buffer): 1045
  // pixels, all exactly (200, 100, 50), this FNV-1a hash of the coverage.
  uint64_t hash = 1469598103934665603ull;
  int count = 0;
  for (size_t i = 0; i < pixels.size(); i += 4) {
    const bool on = pixels[i] != 0;
    if (on) {
      ++count;
      EXPECT_EQ(pixels[i + 1], 100);
      EXPECT_EQ(pixels[i + 2], 50);
    }
    hash = (hash ^ static_cast<uint64_t>(on)) * 1099511628211ull;
  }
  EXPECT_EQ(count, 1045);
  EXPECT_EQ(hash, 0x27486690a0314030ull);
}

TEST_F(RenderGeometryTest, RectEqualsItsPolygon) {
  const auto rect = render([] { glRecti(0, 0, 1, 1); });
  const auto polygon = render([] {
    glBegin(GL_POLYGON);
    glVertex2i(0, 0);
    glVertex2i(1, 0);
    glVertex2i(1, 1);
    glVertex2i(0, 1);
    glEnd();
  });
  EXPECT_EQ(rect, polygon);
  EXPECT_EQ(lit_pixels(rect), kWidth * kHeight / 4);  // the upper right quarter
}

TEST_F(RenderGeometryTest, CurrentValuesReadBackAsMesaStoresThem) {
  GLfloat c[4];
  glColor4b(-128, -1, 0, 127);
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], -1.0f);
  EXPECT_EQ(c[1], -0.00392156886f);
  EXPECT_EQ(c[2], 0.00392156886f);
  EXPECT_EQ(c[3], 1.0f);
  glColor4us(0, 1, 32768, 65535);
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[2], 0.500007629f);
  glNormal3b(1, -1, 2);
  glGetFloatv(GL_CURRENT_NORMAL, c);
  EXPECT_EQ(c[0], 0.011764707f);
  EXPECT_EQ(c[1], -0.00392156886f);
  EXPECT_EQ(c[2], 0.0196078438f);
  glTexCoord1s(3);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
  EXPECT_EQ(c[0], 3.0f);
  EXPECT_EQ(c[3], 1.0f);
}

// A run of bad calls, each followed by glGetError: the codes llvmpipe gave
// for the same calls (probe programs, GL_INVALID_ENUM = 0x500 …).
TEST_F(RenderGeometryTest, BadCallsGiveMesasErrorSequence) {
  std::vector<GLenum> errors;
  auto check = [&] { errors.push_back(glGetError()); };
  // clang-format off
  glBegin(0x1234); check();
  glEnd(); check();
  glBegin(GL_POINTS); glBegin(GL_POINTS); glEnd(); check();
  glBegin(GL_POINTS); glRectf(0, 0, 1, 1); glEnd(); check();
  glBegin(GL_POINTS); glArrayElement(0); glEdgeFlag(0); glMultiTexCoord2f(GL_TEXTURE1, 1, 2); glIndexi(1); glEnd(); check();
  glBegin(GL_POINTS); glNewList(1, GL_COMPILE); glEnd(); check();
  glBegin(GL_POINTS); glDrawArrays(GL_POINTS, 0, 0); glEnd(); check();
  glBegin(GL_POINTS); glVertexPointer(2, GL_FLOAT, 0, nullptr); glEnd(); check();
  glGenLists(-1); check();
  glNewList(0, GL_COMPILE); check();
  glNewList(1, 0x1234); check();
  glNewList(1, GL_COMPILE); glNewList(2, GL_COMPILE); check(); glEndList(); check();
  glEndList(); check();
  glDeleteLists(1, -1); check();
  glCallLists(1, 0x1234, nullptr); check();
  glCallLists(-1, GL_BYTE, nullptr); check();
  glVertexPointer(1, GL_FLOAT, 0, nullptr); check();
  glVertexPointer(2, GL_BYTE, 0, nullptr); check();
  glVertexPointer(2, GL_FLOAT, -1, nullptr); check();
  glColorPointer(2, GL_FLOAT, 0, nullptr); check();
  glColorPointer(4, GL_UNSIGNED_INT, 0, nullptr); check();
  glNormalPointer(GL_UNSIGNED_BYTE, 0, nullptr); check();
  glTexCoordPointer(2, GL_BYTE, 0, nullptr); check();
  glEdgeFlagPointer(-1, nullptr); check();
  glDrawArrays(0x1234, 0, 0); check();
  glDrawArrays(GL_POINTS, 0, -1); check();
  glDrawElements(GL_POINTS, 1, GL_BYTE, nullptr); check();
  glDrawElements(0x1234, -1, 0x1, nullptr); check();
  glDrawRangeElements(GL_POINTS, 5, 4, 1, GL_UNSIGNED_INT, nullptr); check();
  glEnableClientState(0x1234); check();
  glEnableClientState(GL_INDEX_ARRAY); check();
  glInterleavedArrays(0x1234, 0, nullptr); check();
  glInterleavedArrays(GL_V2F, -1, nullptr); check();
  glPopClientAttrib(); check();
  for (int i = 0; i < 17; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  check();
  glClientActiveTexture(GL_TEXTURE0 + 8); check();
  glPushClientAttrib(0x1234567); check();
  // clang-format on
  const std::vector<GLenum> mesa = {
      0x500, 0x502, 0x502, 0x502, 0,     0x502, 0x502, 0x502, 0x501, 0x501, 0x500, 0x502, 0,
      0x502, 0x501, 0x500, 0x501, 0x501, 0x500, 0x501, 0x501, 0,     0x500, 0x500, 0x501, 0x500,
      0x501, 0x500, 0x501, 0x501, 0x500, 0,     0x500, 0x501, 0x504, 0x503, 0x500, 0x503};
  EXPECT_EQ(errors, mesa);
}

}  // namespace
