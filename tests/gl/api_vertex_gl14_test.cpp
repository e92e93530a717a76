// The GL 1.4 vertex-stage commands where Candela follows the spec and Mesa
// does not (so tests/conformance cannot compare them), and what reaches the
// pipeline: glPointParameter's off-axis distance, the secondary
// colour and fog coordinate of every route (immediate, arrays,
// glArrayElement, display lists), glMultiDraw*, GL_COLOR_SUM in the
// attribute groups, and glSecondaryColorPointer's sizes.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "gl/gl_headers.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;

// A current OSMesa context on a size × size RGBA8 buffer, optionally
// multisampled (OSMESA_SAMPLES_CANDELA), with window-aligned eye space.
struct RenderContext {
  explicit RenderContext(int pixels, int samples = 0)
      : size(pixels), buffer(size_t(pixels * pixels * 4)) {
    const int attributes[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_SAMPLES_CANDELA, samples, 0};
    handle = OSMesaCreateContextAttribs(attributes, nullptr);
    if (handle) OSMesaMakeCurrent(handle, buffer.data(), GL_UNSIGNED_BYTE, size, size);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-size / 2.0, size / 2.0, -size / 2.0, size / 2.0, 0, 100);
    glMatrixMode(GL_MODELVIEW);
  }
  ~RenderContext() {
    if (handle) OSMesaDestroyContext(handle);
  }
  void point(float x, float y, float z) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glVertex3f(x, y, z);
    glEnd();
    glFinish();
  }
  int lit_pixels() const {
    int lit = 0;
    for (size_t i = 0; i < buffer.size(); i += 4) lit += buffer[i] != 0;
    return lit;
  }
  int red(int x, int y) const { return buffer[static_cast<size_t>((y * size + x) * 4)]; }
  int size;
  std::vector<unsigned char> buffer;
  OSMesaContext handle = nullptr;
};

TEST(PointParameters, DistanceIsTheEyeDistanceNotDepth) {
  RenderContext context(64);
  ASSERT_NE(context.handle, nullptr);
  const GLfloat quadratic[3] = {0, 0, 1};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointSize(100);
  context.point(3, 0, -4);  // d = 5: 20 pixels wide (Mesa draws 25, from |z| = 4)
  EXPECT_EQ(context.lit_pixels(), 20 * 20);
  context.point(0, 0, -4);
  EXPECT_EQ(context.lit_pixels(), 25 * 25);
  EXPECT_EQ(glGetError(), GLenum{GL_NO_ERROR});
}

// §3.3 lets an implementation fade thin points under multisampling;
// llvmpipe does not, nor Candela: the threshold changes nothing drawn.
TEST(PointParameters, FadeThresholdChangesNothingUnderMultisampling) {
  RenderContext context(32, 4);
  ASSERT_NE(context.handle, nullptr);
  const GLfloat quadratic[3] = {0, 0, 1};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
  glPointSize(8);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  context.point(0.5f, 0.5f, -4);  // derived size 2
  const std::vector<unsigned char> unfaded = context.buffer;
  EXPECT_GT(context.lit_pixels(), 0);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 4);
  context.point(0.5f, 0.5f, -4);
  EXPECT_EQ(context.buffer, unfaded);
}

TEST(PointParameters, NoFadeSingleSampled) {
  RenderContext context(32);
  ASSERT_NE(context.handle, nullptr);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 10);
  glPointSize(3);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  context.point(0.5f, 0.5f, -4);
  EXPECT_EQ(context.lit_pixels(), 9);
  EXPECT_EQ(context.red(16, 16), 255);
}

TEST(PointParameters, ClampWithoutAttenuation) {
  RenderContext context(32);
  ASSERT_NE(context.handle, nullptr);
  glPointSize(10);
  glPointParameterf(GL_POINT_SIZE_MAX, 4);
  context.point(0, 0, -1);
  EXPECT_EQ(context.lit_pixels(), 16);
  glPointParameterf(GL_POINT_SIZE_MAX, 255);
  glPointParameterf(GL_POINT_SIZE_MIN, 12);
  context.point(0, 0, -1);
  EXPECT_EQ(context.lit_pixels(), 144);
}

TEST_F(GlTest, FailedPointParametersChangeNothing) {
  glPointParameterf(GL_POINT_SIZE_MIN, 2);
  glPointParameterf(GL_POINT_SIZE_MIN, -1);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glPointParameterf(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);  // GL 2.0: not here
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  glPointParameterfv(GL_POINT_SIZE_MAX, nullptr);  // nothing to read: ignored
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
  EXPECT_EQ(context.state.point.size_min, 2.0f);
}

TEST_F(GlTest, SecondaryColourAndFogCoordinateReachTheVertices) {
  glSecondaryColor3f(0.25f, 0.5f, 0.75f);
  glFogCoordf(3);
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glSecondaryColor3ub(255, 0, 51);
  glVertex2f(1, 0);
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices[0].secondary_color, Vec3(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(draws[0].vertices[1].secondary_color, Vec3(1, 0, 0.2f));
  EXPECT_EQ(draws[0].vertices[1].fog_coord, 3.0f);
}

TEST_F(GlTest, SecondaryColourAndFogCoordinateArrays) {
  static const GLfloat positions[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  static const GLushort secondaries[3][4] = {{65535, 0, 0, 9}, {0, 65535, 0, 9}, {0, 0, 13107, 9}};
  static const GLdouble fog[3][2] = {{0.5, -1}, {1.5, -1}, {2.5, -1}};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 4 * sizeof(GLushort), secondaries);
  glFogCoordPointer(GL_DOUBLE, 2 * sizeof(GLdouble), fog);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
  glEnableClientState(GL_FOG_COORD_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices[0].secondary_color, Vec3(1, 0, 0));
  EXPECT_FLOAT_EQ(draws[0].vertices[2].secondary_color.z, 0.2f);
  EXPECT_EQ(draws[0].vertices[1].fog_coord, 1.5f);
  // glArrayElement makes them current.
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  EXPECT_EQ(context.state.current.secondary_color, Vec4(0, 1, 0, 1));
  EXPECT_EQ(context.state.current.fog_coord, 1.5f);
  // Disabled arrays: the current values.
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  glSecondaryColor3f(0.5f, 0.5f, 0.5f);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(draws.back().vertices[0].secondary_color, Vec3(0.5f, 0.5f, 0.5f));
  EXPECT_EQ(draws.back().vertices[0].fog_coord, 1.5f);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

// A compiled draw keeps its arrays' values and takes the current values of
// disabled arrays at playback (§5.4).
TEST_F(GlTest, CompiledArrayDrawsRefreshOnlyDisabledAttributes) {
  static GLfloat positions[2][2] = {{0, 0}, {1, 0}};
  static GLfloat fog[2] = {4, 5};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glFogCoordPointer(GL_FLOAT, 0, fog);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_FOG_COORD_ARRAY);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawArrays(GL_POINTS, 0, 2);
  glEndList();
  fog[0] = 40;
  glSecondaryColor3f(0, 0, 1);
  glCallList(list);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices[0].fog_coord, 4.0f);
  EXPECT_EQ(draws[0].vertices[1].secondary_color, Vec3(0, 0, 1));
}

TEST_F(GlTest, MultiDrawIsOneDrawPerPrimitive) {
  static const GLfloat positions[6][2] = {{0, 0}, {1, 0}, {0, 1}, {2, 2}, {3, 2}, {2, 3}};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLint first[3] = {0, 3, 1};
  const GLsizei count[3] = {3, 3, 0};
  glMultiDrawArrays(GL_TRIANGLES, first, count, 3);
  ASSERT_EQ(draws.size(), 2u);  // the empty one draws nothing
  EXPECT_EQ(draws[1].vertices[0].position, Vec4(2, 2, 0, 1));
  static const GLubyte indices[2][3] = {{2, 1, 0}, {5, 4, 3}};
  const GLvoid* const lists[2] = {indices[0], indices[1]};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glMultiDrawElementsEXT(GL_TRIANGLES, count, GL_UNSIGNED_BYTE, lists, 2);
  glEndList();
  ASSERT_EQ(draws.size(), 4u);
  EXPECT_EQ(draws[3].vertices[0].position, Vec4(2, 3, 0, 1));
  glCallList(list);
  EXPECT_EQ(draws.size(), 6u);
  glMultiDrawArrays(GL_TRIANGLES, nullptr, nullptr, 2);  // nothing to read
  EXPECT_EQ(draws.size(), 6u);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

// Table 6.15: GL_COLOR_SUM belongs to the fog and enable groups (Mesa 22.3
// restores it with neither).
TEST_F(GlTest, ColorSumIsRestoredByFogAndEnableBits) {
  for (GLbitfield bit : {GLbitfield{GL_FOG_BIT}, GLbitfield{GL_ENABLE_BIT}}) {
    glEnable(GL_COLOR_SUM);
    glPushAttrib(bit);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM)) << bit;
  }
}

// GL 1.4 table 2.4: secondary colour arrays have 3 components (Mesa also
// takes 4); a rejected pointer call changes nothing.
TEST_F(GlTest, SecondaryColorPointerTakesThreeComponents) {
  static const GLubyte data[8] = {};
  glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 4, data);
  glSecondaryColorPointer(4, GL_FLOAT, 0, data + 1);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glSecondaryColorPointer(3, GL_FLOAT, -1, data + 2);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glFogCoordPointer(GL_FLOAT, -4, data + 3);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  const ArrayPointer& secondary = context.client.arrays.secondary_color;
  EXPECT_EQ(secondary.pointer, data);
  EXPECT_EQ(secondary.stride, 4);
  EXPECT_EQ(secondary.type, GLenum{GL_UNSIGNED_BYTE});
  EXPECT_EQ(context.client.arrays.fog_coord.stride, 0);
}

}  // namespace
}  // namespace candela::gl
