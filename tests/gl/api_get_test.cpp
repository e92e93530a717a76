// glGet*: initial state per the spec's tables, limits as Mesa reports
// them, and the §6.1.2 conversions between query types.
#include <gtest/gtest.h>

#include <climits>
#include <cstring>

#include "gl/get_table.hpp"
#include "gl/limits.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using GetTest = OsmesaTest;

struct Expected {
  GLenum name;
  std::vector<GLint> values;
};

TEST_F(GetTest, InitialIntegerState) {
  const Expected expected[] = {
      {GL_MATRIX_MODE, {GL_MODELVIEW}},
      {GL_MODELVIEW_STACK_DEPTH, {1}},
      {GL_PROJECTION_STACK_DEPTH, {1}},
      {GL_TEXTURE_STACK_DEPTH, {1}},
      {GL_VIEWPORT, {0, 0, kWidth, kHeight}},
      {GL_SCISSOR_BOX, {0, 0, kWidth, kHeight}},
      {GL_DEPTH_RANGE, {0, INT_MAX}},
      {GL_SHADE_MODEL, {GL_SMOOTH}},
      {GL_POLYGON_MODE, {GL_FILL, GL_FILL}},
      {GL_CULL_FACE_MODE, {GL_BACK}},
      {GL_FRONT_FACE, {GL_CCW}},
      {GL_POINT_SIZE, {1}},
      {GL_LINE_WIDTH, {1}},
      {GL_LINE_STIPPLE_PATTERN, {0xFFFF}},
      {GL_LINE_STIPPLE_REPEAT, {1}},
      {GL_POLYGON_OFFSET_FACTOR, {0}},
      {GL_POLYGON_OFFSET_UNITS, {0}},
      {GL_DEPTH_FUNC, {GL_LESS}},
      {GL_DEPTH_WRITEMASK, {1}},
      {GL_DEPTH_CLEAR_VALUE, {INT_MAX}},
      {GL_COLOR_WRITEMASK, {1, 1, 1, 1}},
      {GL_COLOR_CLEAR_VALUE, {0, 0, 0, 0}},
      {GL_DRAW_BUFFER, {GL_FRONT}},
      {GL_READ_BUFFER, {GL_FRONT}},
      {GL_PERSPECTIVE_CORRECTION_HINT, {GL_DONT_CARE}},
      {GL_FOG_HINT, {GL_DONT_CARE}},
      {GL_PACK_ALIGNMENT, {4}},
      {GL_UNPACK_ALIGNMENT, {4}},
      {GL_PACK_ROW_LENGTH, {0}},
      {GL_UNPACK_SKIP_PIXELS, {0}},
      {GL_PACK_SWAP_BYTES, {0}},
      {GL_CURRENT_COLOR, {INT_MAX, INT_MAX, INT_MAX, INT_MAX}},
      {GL_CURRENT_NORMAL, {0, 0, INT_MAX}},
      {GL_CURRENT_TEXTURE_COORDS, {0, 0, 0, 1}},
      {GL_CURRENT_RASTER_POSITION_VALID, {1}},
      {GL_EDGE_FLAG, {1}},
      {GL_LIST_BASE, {0}},
      {GL_LIST_INDEX, {0}},
      {GL_LIST_MODE, {0}},
      {GL_VERTEX_ARRAY_SIZE, {4}},
      {GL_VERTEX_ARRAY_TYPE, {GL_FLOAT}},
      {GL_NORMAL_ARRAY_TYPE, {GL_FLOAT}},
      {GL_COLOR_ARRAY_SIZE, {4}},
      {GL_TEXTURE_COORD_ARRAY_SIZE, {4}},
      {GL_EDGE_FLAG_ARRAY_STRIDE, {0}},
      {GL_ACTIVE_TEXTURE, {GL_TEXTURE0}},
      {GL_CLIENT_ACTIVE_TEXTURE, {GL_TEXTURE0}},
      {GL_ATTRIB_STACK_DEPTH, {0}},
      {GL_RENDER_MODE, {GL_RENDER}},
      // Limits, as Mesa llvmpipe reports them (Candela: 6 clip planes, 4 units).
      {GL_MAX_MODELVIEW_STACK_DEPTH, {32}},
      {GL_MAX_PROJECTION_STACK_DEPTH, {32}},
      {GL_MAX_TEXTURE_STACK_DEPTH, {10}},
      {GL_MAX_ATTRIB_STACK_DEPTH, {16}},
      {GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, {16}},
      {GL_MAX_NAME_STACK_DEPTH, {64}},
      {GL_MAX_LIST_NESTING, {64}},
      {GL_MAX_VIEWPORT_DIMS, {16384, 16384}},
      {GL_MAX_CLIP_PLANES, {8}},
      {GL_MAX_LIGHTS, {8}},
      {GL_MAX_TEXTURE_SIZE, {16384}},
      {GL_MAX_TEXTURE_UNITS, {4}},
      {GL_SUBPIXEL_BITS, {8}},
      {GL_ALIASED_POINT_SIZE_RANGE, {1, 255}},
      {GL_SMOOTH_LINE_WIDTH_RANGE, {1, 255}},
      {GL_SMOOTH_LINE_WIDTH_GRANULARITY, {0}},
      {GL_RGBA_MODE, {1}},
      {GL_DOUBLEBUFFER, {0}},
      {GL_AUX_BUFFERS, {0}},
      {GL_RED_BITS, {8}},
      {GL_ALPHA_BITS, {8}},
      {GL_DEPTH_BITS, {24}},
      {GL_STENCIL_BITS, {0}},
      {GL_ACCUM_RED_BITS, {0}},
  };
  for (const Expected& e : expected) {
    GLint values[16];
    std::fill(std::begin(values), std::end(values), -77);
    glGetIntegerv(e.name, values);
    for (size_t i = 0; i < e.values.size(); ++i)
      EXPECT_EQ(values[i], e.values[i]) << std::hex << e.name << " [" << i << "]";
    EXPECT_EQ(values[e.values.size()], -77) << "wrote past the count of " << std::hex << e.name;
  }
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(GetTest, InitialMatricesAreIdentity) {
  const GLenum names[] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX,
                          GL_TRANSPOSE_MODELVIEW_MATRIX};
  for (GLenum name : names) {
    GLdouble m[16];
    glGetDoublev(name, m);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(m[i], i % 5 == 0 ? 1.0 : 0.0);
  }
}

TEST_F(GetTest, ConversionsBetweenTypes) {
  glClearColor(0.5f, -0.5f, 1.5f, 0.25f);  // stored clamped
  GLint i[4];
  GLfloat f[4];
  GLboolean b[4];
  glGetIntegerv(GL_COLOR_CLEAR_VALUE, i);
  EXPECT_EQ(i[0], 1073741823);  // Mesa: (2^31 − 1)·c truncated
  EXPECT_EQ(i[1], 0);
  EXPECT_EQ(i[2], INT_MAX);
  EXPECT_EQ(i[3], 536870911);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
  EXPECT_FLOAT_EQ(f[2], 1.0f);
  glGetBooleanv(GL_COLOR_CLEAR_VALUE, b);
  EXPECT_EQ(b[0], GL_TRUE);
  EXPECT_EQ(b[1], GL_FALSE);

  glPointSize(2.5f);
  EXPECT_EQ(get_integer(GL_POINT_SIZE), 3);  // rounded to nearest
  glPolygonOffset(1.5f, -2.5f);
  EXPECT_EQ(get_integer(GL_POLYGON_OFFSET_FACTOR), 2);
  EXPECT_EQ(get_integer(GL_POLYGON_OFFSET_UNITS), -3);
  glPolygonOffset(1e30f, -1e30f);
  EXPECT_EQ(get_integer(GL_POLYGON_OFFSET_FACTOR), INT_MAX);
  EXPECT_EQ(get_integer(GL_POLYGON_OFFSET_UNITS), INT_MIN);

  glDepthRange(0.25, 2.0);
  glGetIntegerv(GL_DEPTH_RANGE, i);
  EXPECT_EQ(i[0], 536870911);
  EXPECT_EQ(i[1], INT_MAX);

  GLdouble d;
  glGetDoublev(GL_DEPTH_FUNC, &d);
  EXPECT_EQ(d, GL_LESS);
  glGetBooleanv(GL_DEPTH_FUNC, b);
  EXPECT_EQ(b[0], GL_TRUE);
  glGetFloatv(GL_DEPTH_WRITEMASK, f);
  EXPECT_EQ(f[0], 1.0f);
  glDepthMask(GL_FALSE);
  glGetFloatv(GL_DEPTH_WRITEMASK, f);
  EXPECT_EQ(f[0], 0.0f);
  glGetBooleanv(GL_LINE_STIPPLE_PATTERN, b);
  EXPECT_EQ(b[0], GL_TRUE);
}

TEST_F(GetTest, NormalizedOutOfRangeMatchesMesa) {
  context().state.current.color = {0.5f, -0.5f, 2.0f, -1.0f};
  GLint i[4];
  glGetIntegerv(GL_CURRENT_COLOR, i);
  EXPECT_EQ(i[0], 1073741823);
  EXPECT_EQ(i[1], -1073741823);
  EXPECT_EQ(i[2], INT_MIN);  // x86's conversion of an out-of-range value
  EXPECT_EQ(i[3], -INT_MAX);
}

TEST_F(GetTest, FramebufferBitsFollowTheFormat) {
  create(OSMESA_RGB_565, 16, GL_UNSIGNED_SHORT_5_6_5, 2);
  EXPECT_EQ(get_integer(GL_RED_BITS), 5);
  EXPECT_EQ(get_integer(GL_GREEN_BITS), 6);
  EXPECT_EQ(get_integer(GL_ALPHA_BITS), 0);
  EXPECT_EQ(get_integer(GL_DEPTH_BITS), 16);
  create(OSMESA_RGBA, 0, GL_FLOAT, 16);
  EXPECT_EQ(get_integer(GL_BLUE_BITS), 32);
  EXPECT_EQ(get_integer(GL_DEPTH_BITS), 0);
}

TEST_F(GetTest, Errors) {
  GLint value = -5;
  glGetIntegerv(0x1234, &value);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  EXPECT_EQ(value, -5);
  glGetIntegerv(GL_VIEWPORT, nullptr);  // no crash
  EXPECT_EQ(error(), GL_NO_ERROR);
  context().begin_end.active = true;
  glGetFloatv(GL_VIEWPORT, nullptr);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
}

TEST_F(GetTest, EveryTableRowAnswersEveryQueryType) {
  for (const GetEntry& entry : get_table()) {
    ASSERT_LE(entry.count, kMaxGetValues);
    GLboolean b[kMaxGetValues];
    GLint i[kMaxGetValues];
    GLfloat f[kMaxGetValues];
    GLdouble d[kMaxGetValues];
    glGetBooleanv(entry.name, b);
    glGetIntegerv(entry.name, i);
    glGetFloatv(entry.name, f);
    glGetDoublev(entry.name, d);
    ASSERT_EQ(error(), GL_NO_ERROR) << std::hex << entry.name;
    for (int k = 0; k < entry.count; ++k) {
      EXPECT_EQ(b[k], d[k] != 0.0 ? GL_TRUE : GL_FALSE) << std::hex << entry.name;
      EXPECT_EQ(f[k], static_cast<float>(d[k])) << std::hex << entry.name;
    }
  }
  // Each enum has one row.
  for (size_t a = 0; a < get_table().size(); ++a)
    for (size_t b = a + 1; b < get_table().size(); ++b)
      EXPECT_NE(get_table()[a].name, get_table()[b].name) << std::hex << get_table()[a].name;
}

TEST_F(GetTest, PointersAndStrings) {
  void* pointer = reinterpret_cast<void*>(1);
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &pointer);
  EXPECT_EQ(pointer, nullptr);
  int data = 0;
  context().client.arrays.color.pointer = &data;
  glGetPointerv(GL_COLOR_ARRAY_POINTER, &pointer);
  EXPECT_EQ(pointer, &data);
  glGetPointerv(0x1234, &pointer);
  EXPECT_EQ(error(), GL_INVALID_ENUM);

  auto str = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
  };
  EXPECT_EQ(str(GL_VENDOR), "Candela");
  EXPECT_EQ(str(GL_VERSION).rfind("1.3 Candela ", 0), 0u) << str(GL_VERSION);
  // Each listed extension is one Candela implements; multitexture's ARB
  // entry points are there.
  const std::string extensions = str(GL_EXTENSIONS);
  EXPECT_NE(extensions.find("GL_WIN_phong_shading"), std::string::npos);
  EXPECT_NE(extensions.find("GL_ARB_multitexture"), std::string::npos);
  EXPECT_NE(OSMesaGetProcAddress("glActiveTextureARB"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("glMultiTexCoord2fARB"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("glClientActiveTextureARB"), nullptr);
  EXPECT_NE(str(GL_RENDERER), "(null)");
  EXPECT_EQ(str(0x1234), "(null)");
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  context().begin_end.active = true;
  EXPECT_EQ(str(GL_VENDOR), "(null)");
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
}

}  // namespace
}  // namespace candela::gl::testing
