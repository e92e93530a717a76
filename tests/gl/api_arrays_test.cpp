// Vertex arrays through the C API: every component type, size and stride,
// index types, interleaved formats, client attribute stack, errors, and
// arrays compiled into display lists.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <vector>

#include "gl/component_conversion.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;
using ArraysTest = GlTest;

// Element k of `size` components of T, at `stride` bytes (0: packed),
// component c = base + 10 k + c.
template <class T>
std::vector<std::byte> make_array(int count, int size, int stride, int base) {
  const size_t element_stride =
      stride != 0 ? static_cast<size_t>(stride) : static_cast<size_t>(size) * sizeof(T);
  std::vector<std::byte> bytes(element_stride * static_cast<size_t>(count) + 16, std::byte{0xEE});
  for (int k = 0; k < count; ++k)
    for (int c = 0; c < size; ++c) {
      const T value = static_cast<T>(base + 10 * k + c);
      const size_t offset =
          static_cast<size_t>(k) * element_stride + static_cast<size_t>(c) * sizeof(T);
      std::memcpy(&bytes.at(offset), &value, sizeof(T));
    }
  return bytes;
}

template <class T>
void check_vertex_arrays(ArraysTest& test, GLenum type) {
  for (int size = 2; size <= 4; ++size)
    for (int stride : {0, 40}) {
      const auto bytes = make_array<T>(3, size, stride, 1);
      glVertexPointer(size, type, stride, bytes.data());
      glEnableClientState(GL_VERTEX_ARRAY);
      test.draws.clear();
      glDrawArrays(GL_TRIANGLES, 0, 3);
      ASSERT_EQ(test.draws.size(), 1u) << type << " " << size << " " << stride;
      for (int k = 0; k < 3; ++k) {
        const float b = 1.0f + 10.0f * k;
        const Vec4 expected{b, b + 1, size > 2 ? b + 2 : 0.0f, size > 3 ? b + 3 : 1.0f};
        EXPECT_EQ(test.draws[0].vertices[k].position, expected) << type << " " << size;
      }
    }
}

TEST_F(ArraysTest, VertexArraysOfEveryTypeSizeAndStride) {
  check_vertex_arrays<GLshort>(*this, GL_SHORT);
  check_vertex_arrays<GLint>(*this, GL_INT);
  check_vertex_arrays<GLfloat>(*this, GL_FLOAT);
  check_vertex_arrays<GLdouble>(*this, GL_DOUBLE);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

template <class T>
void check_color_arrays(ArraysTest& test, GLenum type) {
  const GLfloat positions[6] = {0, 0, 1, 0, 0, 1};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  for (int size = 3; size <= 4; ++size)
    for (int stride : {0, 36}) {
      const auto bytes = make_array<T>(3, size, stride, 1);
      glColorPointer(size, type, stride, bytes.data());
      test.draws.clear();
      glDrawArrays(GL_TRIANGLES, 0, 3);
      ASSERT_EQ(test.draws.size(), 1u);
      for (int k = 0; k < 3; ++k) {
        const auto c = [&](int i) { return normalized_to_float(static_cast<T>(1 + 10 * k + i)); };
        const Vec4 expected{c(0), c(1), c(2), size > 3 ? c(3) : 1.0f};
        EXPECT_EQ(test.draws[0].vertices[k].color, expected) << type << " " << size;
      }
    }
}

TEST_F(ArraysTest, ColorArraysOfEveryTypeAreNormalised) {
  check_color_arrays<GLbyte>(*this, GL_BYTE);
  check_color_arrays<GLubyte>(*this, GL_UNSIGNED_BYTE);
  check_color_arrays<GLshort>(*this, GL_SHORT);
  check_color_arrays<GLushort>(*this, GL_UNSIGNED_SHORT);
  check_color_arrays<GLint>(*this, GL_INT);
  check_color_arrays<GLuint>(*this, GL_UNSIGNED_INT);
  check_color_arrays<GLfloat>(*this, GL_FLOAT);
  check_color_arrays<GLdouble>(*this, GL_DOUBLE);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

template <class T>
void check_normal_arrays(ArraysTest& test, GLenum type) {
  const GLint positions[4] = {0, 0, 1, 1};
  glVertexPointer(2, GL_INT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (int stride : {0, 30}) {
    const auto bytes = make_array<T>(2, 3, stride, -3);
    glNormalPointer(type, stride, bytes.data());
    test.draws.clear();
    glDrawArrays(GL_LINES, 0, 2);
    ASSERT_EQ(test.draws.size(), 1u);
    for (int k = 0; k < 2; ++k) {
      const auto c = [&](int i) { return normalized_to_float(static_cast<T>(-3 + 10 * k + i)); };
      EXPECT_EQ(test.draws[0].vertices[k].normal, Vec3(c(0), c(1), c(2))) << type;
    }
  }
}

TEST_F(ArraysTest, NormalArraysOfEveryTypeAreNormalised) {
  check_normal_arrays<GLbyte>(*this, GL_BYTE);
  check_normal_arrays<GLshort>(*this, GL_SHORT);
  check_normal_arrays<GLint>(*this, GL_INT);
  check_normal_arrays<GLfloat>(*this, GL_FLOAT);
  check_normal_arrays<GLdouble>(*this, GL_DOUBLE);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

template <class T>
void check_texcoord_arrays(ArraysTest& test, GLenum type) {
  const GLshort positions[4] = {0, 0, 1, 1};
  glVertexPointer(2, GL_SHORT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  for (int size = 1; size <= 4; ++size) {
    const auto bytes = make_array<T>(2, size, 0, 2);
    glTexCoordPointer(size, type, 0, bytes.data());
    test.draws.clear();
    glDrawArrays(GL_LINES, 0, 2);
    ASSERT_EQ(test.draws.size(), 1u);
    for (int k = 0; k < 2; ++k) {
      const float b = 2.0f + 10.0f * k;
      const Vec4 expected{b, size > 1 ? b + 1 : 0.0f, size > 2 ? b + 2 : 0.0f,
                          size > 3 ? b + 3 : 1.0f};
      EXPECT_EQ(test.draws[0].vertices[k].texcoords[1], expected) << type << " " << size;
      EXPECT_EQ(test.draws[0].vertices[k].texcoords[0], Vec4(0, 0, 0, 1));  // unit 0: current
    }
  }
  glClientActiveTexture(GL_TEXTURE0);
}

TEST_F(ArraysTest, TexCoordArraysOfEveryTypeOnTheClientActiveUnit) {
  check_texcoord_arrays<GLshort>(*this, GL_SHORT);
  check_texcoord_arrays<GLint>(*this, GL_INT);
  check_texcoord_arrays<GLfloat>(*this, GL_FLOAT);
  check_texcoord_arrays<GLdouble>(*this, GL_DOUBLE);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_TRUE(context.client.arrays.texcoord[1].enabled);
  EXPECT_FALSE(context.client.arrays.texcoord[0].enabled);
}

TEST_F(ArraysTest, EdgeFlagArray) {
  const GLfloat positions[6] = {0, 0, 1, 0, 0, 1};
  const GLboolean flags[6] = {GL_TRUE, 0, GL_FALSE, 0, GL_TRUE, 0};  // stride 2
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glEdgeFlagPointer(2, flags);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_TRUE(draws[0].vertices[0].edge_flag);
  EXPECT_FALSE(draws[0].vertices[1].edge_flag);
  EXPECT_TRUE(draws[0].vertices[2].edge_flag);
}

TEST_F(ArraysTest, DisabledArraysTakeTheCurrentValuesAndDrawsLeaveThem) {
  const GLfloat positions[6] = {0, 0, 1, 0, 0, 1};
  const GLfloat colors[12] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1, 0, 0};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_FLOAT, 0, colors);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glNormal3f(0, 1, 0);
  glColor4f(1, 1, 1, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices[1].color, Vec4(0.5f, 0.6f, 0.7f, 0.8f));
  EXPECT_EQ(draws[0].vertices[1].normal, Vec3(0, 1, 0));
  // Mesa leaves the current colour as it was after glDrawArrays/glDrawElements.
  EXPECT_EQ(context.state.current.color, Vec4(1, 1, 1, 1));
  const GLuint indices[3] = {2, 1, 0};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, indices);
  EXPECT_EQ(context.state.current.color, Vec4(1, 1, 1, 1));
  // glArrayElement is glColor + glVertex: the colour becomes current.
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  EXPECT_EQ(context.state.current.color, Vec4(0.5f, 0.6f, 0.7f, 0.8f));
  glArrayElement(2);  // outside glBegin/glEnd too (Mesa)
  EXPECT_EQ(context.state.current.color, Vec4(0.9f, 1, 0, 0));
  glDisableClientState(GL_VERTEX_ARRAY);
  glArrayElement(0);
  EXPECT_EQ(context.state.current.color, Vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, ArrayElementInsideBeginEndEmitsVertices) {
  const GLint positions[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  glVertexPointer(2, GL_INT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS);
  for (int k : {3, 2, 1, 0}) glArrayElement(k);
  glArrayElement(-1);  // before the array: ignored
  glEnd();
  ASSERT_EQ(draws.size(), 1u);
  ASSERT_EQ(draws[0].vertices.size(), 4u);
  EXPECT_EQ(draws[0].vertices[0].position, Vec4(0, 1, 0, 1));
  EXPECT_EQ(draws[0].vertices[3].position, Vec4(0, 0, 0, 1));
  EXPECT_EQ(draws[0].vertices[2].color, Vec4(0, 1, 0, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, DrawArraysStartsAtFirst) {
  const GLfloat positions[10] = {0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_LINE_STRIP, 2, 3);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].primitive, pipeline::Primitive::kLineStrip);
  ASSERT_EQ(draws[0].vertices.size(), 3u);
  EXPECT_EQ(draws[0].vertices[0].position, Vec4(2, 2, 0, 1));
  EXPECT_EQ(draws[0].vertices[2].position, Vec4(4, 4, 0, 1));
  glDrawArrays(GL_POINTS, -1, 2);  // no error in Mesa; nothing drawn
  glDrawArrays(GL_POINTS, 0, 0);
  EXPECT_EQ(draws.size(), 1u);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, NothingIsDrawnWithoutAVertexArray) {
  const GLfloat colors[12] = {};
  glColorPointer(4, GL_FLOAT, 0, colors);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnableClientState(GL_VERTEX_ARRAY);  // enabled, but its pointer is null
  glDrawArrays(GL_TRIANGLES, 0, 3);
  const GLubyte indices[3] = {0, 1, 2};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
  EXPECT_TRUE(draws.empty());
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

template <class Index>
void check_index_type(ArraysTest& test, GLenum type) {
  std::vector<GLfloat> positions;
  for (int k = 0; k < 300; ++k) positions.insert(positions.end(), {float(k), float(-k)});
  glVertexPointer(2, GL_FLOAT, 0, positions.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  const Index max_index = sizeof(Index) == 1 ? 255 : 299;
  const Index indices[4] = {5, 0, max_index, 7};
  test.draws.clear();
  glDrawElements(GL_LINES, 4, type, indices);
  ASSERT_EQ(test.draws.size(), 1u);
  ASSERT_EQ(test.draws[0].vertices.size(), 4u);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(test.draws[0].vertices[k].position, Vec4(indices[k], -float(indices[k]), 0, 1));
  test.draws.clear();
  glDrawRangeElements(GL_LINES, 0, max_index, 4, type, indices);
  ASSERT_EQ(test.draws.size(), 1u);
  EXPECT_EQ(test.draws[0].vertices[2].position.x, float(max_index));
}

TEST_F(ArraysTest, DrawElementsOfEveryIndexType) {
  check_index_type<GLubyte>(*this, GL_UNSIGNED_BYTE);
  check_index_type<GLushort>(*this, GL_UNSIGNED_SHORT);
  check_index_type<GLuint>(*this, GL_UNSIGNED_INT);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, PointerErrorsInMesasOrder) {
  glVertexPointer(1, GL_BYTE, -1, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);  // stride first
  glVertexPointer(1, GL_BYTE, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);  // then type
  glVertexPointer(1, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);  // then size
  glVertexPointer(5, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glColorPointer(2, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glColorPointer(3, 0x1234, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glNormalPointer(GL_UNSIGNED_BYTE, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glNormalPointer(GL_UNSIGNED_BYTE, -4, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glTexCoordPointer(0, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glTexCoordPointer(2, GL_BYTE, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glEdgeFlagPointer(-1, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  // None of the bad calls changed anything.
  EXPECT_EQ(context.client.arrays.vertex.size, 4);
  EXPECT_EQ(context.client.arrays.vertex.type, static_cast<GLenum>(GL_FLOAT));
  EXPECT_EQ(context.client.arrays.color.size, 4);
  // The valid ones Mesa accepts.
  const GLbyte data[16] = {};
  glColorPointer(3, GL_BYTE, 0, data);
  glNormalPointer(GL_BYTE, 3, data);
  glTexCoordPointer(1, GL_SHORT, 0, data);
  glVertexPointer(4, GL_DOUBLE, 64, data);
  glEdgeFlagPointer(0, data);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_EQ(context.client.arrays.vertex.stride, 64);
  EXPECT_EQ(context.client.arrays.color.type, static_cast<GLenum>(GL_BYTE));
}

TEST_F(ArraysTest, DrawErrorsInMesasOrder) {
  glDrawArrays(0x1234, 0, -1);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glDrawArrays(GL_POLYGON + 1, 0, 1);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glDrawElements(0x1234, -1, 0x1, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glDrawElements(0x1234, 1, 0x1, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glDrawElements(GL_POINTS, 1, GL_BYTE, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glDrawRangeElements(0x1234, 5, 4, 1, GL_UNSIGNED_INT, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glDrawRangeElements(GL_POINTS, 0, 4, 1, GL_SHORT, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glDrawElements(GL_POINTS, 3, GL_UNSIGNED_INT, nullptr);  // no element buffers: nothing
  EXPECT_EQ(take_error(), GL_NO_ERROR);

  glBegin(GL_POINTS);
  glDrawArrays(0x1234, 0, -1);  // inside glBegin/glEnd first
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glDrawElements(GL_POINTS, -1, GL_UNSIGNED_INT, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glDrawArrays(GL_POINTS, 0, 0);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEnd();
  EXPECT_TRUE(draws.empty());
}

TEST_F(ArraysTest, ClientStateCommandsAreErrorsInsideBeginEnd) {
  const GLfloat data[4] = {};
  glBegin(GL_POINTS);
  glVertexPointer(2, GL_FLOAT, 0, data);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEnableClientState(GL_VERTEX_ARRAY);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glDisableClientState(GL_VERTEX_ARRAY);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glClientActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glInterleavedArrays(GL_V2F, 0, data);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glPopClientAttrib();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_FALSE(context.client.arrays.vertex.enabled);
  EXPECT_EQ(context.client.arrays.vertex.pointer, nullptr);
  EXPECT_TRUE(context.client_attrib_stack.empty());
}

TEST_F(ArraysTest, EnableClientStateEnums) {
  glEnableClientState(0x1234);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glEnableClientState(GL_INDEX_ARRAY);  // accepted and ignored, as Mesa
  glDisableClientState(GL_INDEX_ARRAY);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  for (GLenum array : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                       GL_EDGE_FLAG_ARRAY})
    glEnableClientState(array);
  const VertexArrayState& arrays = context.client.arrays;
  EXPECT_TRUE(arrays.vertex.enabled && arrays.normal.enabled && arrays.color.enabled &&
              arrays.texcoord[0].enabled && arrays.edge_flag.enabled);
  glDisableClientState(GL_NORMAL_ARRAY);
  EXPECT_FALSE(arrays.normal.enabled);
  glClientActiveTexture(GL_TEXTURE0 + pipeline::kMaxTextureUnits);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glClientActiveTextureARB(GL_TEXTURE3);
  EXPECT_EQ(arrays.client_active_texture, static_cast<GLenum>(GL_TEXTURE3));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

// Table 2.5 written out: the components of one element of each format.
struct FormatCase {
  GLenum format;
  int texcoords, colors, normals, vertex;  // component counts
  bool ubyte_color;
};
constexpr FormatCase kFormats[] = {
    {GL_V2F, 0, 0, 0, 2, false},
    {GL_V3F, 0, 0, 0, 3, false},
    {GL_C4UB_V2F, 0, 4, 0, 2, true},
    {GL_C4UB_V3F, 0, 4, 0, 3, true},
    {GL_C3F_V3F, 0, 3, 0, 3, false},
    {GL_N3F_V3F, 0, 0, 3, 3, false},
    {GL_C4F_N3F_V3F, 0, 4, 3, 3, false},
    {GL_T2F_V3F, 2, 0, 0, 3, false},
    {GL_T4F_V4F, 4, 0, 0, 4, false},
    {GL_T2F_C4UB_V3F, 2, 4, 0, 3, true},
    {GL_T2F_C3F_V3F, 2, 3, 0, 3, false},
    {GL_T2F_N3F_V3F, 2, 0, 3, 3, false},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3, false},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4, false},
};

// Writes element k of `format` in order texture, colour, normal, vertex
// (the order of the format names), returning its packed size in bytes.
int write_element(const FormatCase& f, int k, std::byte* out) {
  int offset = 0;
  auto put_floats = [&](int count, float base) {
    for (int i = 0; i < count; ++i) {
      const float value = base + static_cast<float>(i);
      std::memcpy(out + offset, &value, sizeof value);
      offset += 4;
    }
  };
  put_floats(f.texcoords, 100.0f + 10 * k);
  if (f.ubyte_color) {
    for (int i = 0; i < 4; ++i) out[offset + i] = static_cast<std::byte>(50 + 10 * k + i);
    offset += 4;
  } else {
    put_floats(f.colors, 0.25f + k);
  }
  put_floats(f.normals, -5.0f - k);
  put_floats(f.vertex, 1.0f + 10 * k);
  return offset;
}

void check_interleaved(ArraysTest& test, const FormatCase& f, int padding) {
  std::vector<std::byte> bytes(2 * 128, std::byte{0});
  const int packed = write_element(f, 0, bytes.data());
  const int stride = padding == 0 ? 0 : packed + padding;
  write_element(f, 1, bytes.data() + (stride == 0 ? packed : stride));
  glColor4f(9, 9, 9, 9);
  glNormal3f(9, 9, 9);
  glTexCoord4f(9, 9, 9, 9);
  glInterleavedArrays(f.format, stride, bytes.data());
  ASSERT_EQ(test.take_error(), GL_NO_ERROR);
  test.draws.clear();
  glDrawArrays(GL_LINES, 0, 2);
  ASSERT_EQ(test.draws.size(), 1u) << f.format;
  for (int k = 0; k < 2; ++k) {
    const pipeline::VertexInput& v = test.draws[0].vertices[k];
    const float b = 1.0f + 10 * k;
    EXPECT_EQ(v.position, Vec4(b, b + 1, f.vertex > 2 ? b + 2 : 0, f.vertex > 3 ? b + 3 : 1))
        << std::hex << f.format << " element " << k;
    if (f.texcoords) {
      const float t = 100.0f + 10 * k;
      EXPECT_EQ(v.texcoords[0],
                Vec4(t, t + 1, f.texcoords > 2 ? t + 2 : 0, f.texcoords > 3 ? t + 3 : 1));
    } else {
      EXPECT_EQ(v.texcoords[0], Vec4(9, 9, 9, 9));
    }
    if (f.ubyte_color) {
      const auto c = [&](int i) { return normalized_to_float(GLubyte(50 + 10 * k + i)); };
      EXPECT_EQ(v.color, Vec4(c(0), c(1), c(2), c(3)));
    } else if (f.colors) {
      const float c = 0.25f + k;
      EXPECT_EQ(v.color, Vec4(c, c + 1, c + 2, f.colors > 3 ? c + 3 : 1));
    } else {
      EXPECT_EQ(v.color, Vec4(9, 9, 9, 9));
    }
    EXPECT_EQ(v.normal, f.normals ? Vec3(-5.0f - k, -4.0f - k, -3.0f - k) : Vec3(9, 9, 9));
  }
}

TEST_F(ArraysTest, InterleavedArraysAllFourteenFormats) {
  glEnableClientState(GL_EDGE_FLAG_ARRAY);  // glInterleavedArrays disables it
  for (const FormatCase& f : kFormats)
    for (int padding : {0, 12}) check_interleaved(*this, f, padding);
  EXPECT_FALSE(context.client.arrays.edge_flag.enabled);
  glInterleavedArrays(0x1234, -1, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glInterleavedArrays(0x1234, 0, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
}

TEST_F(ArraysTest, ClientAttribStackSavesAndRestoresTheNamedGroups) {
  const GLfloat data[8] = {};
  glVertexPointer(3, GL_FLOAT, 12, data);
  glEnableClientState(GL_VERTEX_ARRAY);
  context.client.pixel_store.unpack.alignment = 8;
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glVertexPointer(2, GL_SHORT, 0, nullptr);
  glDisableClientState(GL_VERTEX_ARRAY);
  glClientActiveTexture(GL_TEXTURE2);
  context.client.pixel_store.unpack.alignment = 1;
  glPopClientAttrib();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  const ArrayPointer& vertex = context.client.arrays.vertex;
  EXPECT_TRUE(vertex.enabled);
  EXPECT_EQ(vertex.size, 3);
  EXPECT_EQ(vertex.stride, 12);
  EXPECT_EQ(vertex.pointer, data);
  EXPECT_EQ(context.client.arrays.client_active_texture, static_cast<GLenum>(GL_TEXTURE0));
  EXPECT_EQ(context.client.pixel_store.unpack.alignment, 1);  // not in the mask

  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  context.client.pixel_store.pack.row_length = 7;
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  EXPECT_EQ(context.client.pixel_store.pack.row_length, 0);
  EXPECT_FALSE(context.client.arrays.vertex.enabled);  // not in the mask
}

TEST_F(ArraysTest, ClientAttribStackDepth) {
  glPopClientAttrib();
  EXPECT_EQ(take_error(), GL_STACK_UNDERFLOW);
  for (int i = 0; i < kMaxClientAttribStackDepth; ++i)
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(take_error(), GL_STACK_OVERFLOW);
  EXPECT_EQ(static_cast<int>(context.client_attrib_stack.size()), kMaxClientAttribStackDepth);
  for (int i = 0; i < kMaxClientAttribStackDepth; ++i) glPopClientAttrib();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glPopClientAttrib();
  EXPECT_EQ(take_error(), GL_STACK_UNDERFLOW);
  glPushClientAttrib(0x12345678);  // unknown bits: no error (Mesa)
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, DisplayListsHoldTheArrayContentsNotThePointers) {
  GLfloat positions[6] = {0, 0, 1, 0, 0, 1};
  GLubyte colors[9] = {255, 0, 0, 0, 255, 0, 0, 0, 255};
  GLushort indices[3] = {2, 1, 0};
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, 3);                // colour: current at playback
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);  // client state: executed now
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, indices);  // colour: from the array
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  glEndList();
  EXPECT_TRUE(draws.empty());
  EXPECT_TRUE(context.client.arrays.color.enabled);
  positions[0] = 100;
  colors[6] = 0;
  indices[0] = 0;
  glDisableClientState(GL_VERTEX_ARRAY);
  glColor3f(0.5f, 0.5f, 0.5f);
  glCallList(list);
  ASSERT_EQ(draws.size(), 3u);
  EXPECT_EQ(draws[0].vertices[0].position, Vec4(0, 0, 0, 1));
  EXPECT_EQ(draws[0].vertices[0].color, Vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(draws[1].vertices[0].position, Vec4(0, 1, 0, 1));
  EXPECT_EQ(draws[1].vertices[0].color, Vec4(0, 0, 1, 1));
  ASSERT_EQ(draws[2].vertices.size(), 1u);
  EXPECT_EQ(draws[2].vertices[0].color, Vec4(0, 1, 0, 1));
  // The recorded glArrayElement made its colour current.
  EXPECT_EQ(context.state.current.color, Vec4(0, 1, 0, 1));
  // Playback again with another current colour: the first draw follows it.
  glColor3f(0.25f, 0.25f, 0.25f);
  draws.clear();
  glCallList(list);
  ASSERT_EQ(draws.size(), 3u);
  EXPECT_EQ(draws[0].vertices[2].color, Vec4(0.25f, 0.25f, 0.25f, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ArraysTest, DrawErrorsInAListAreReportedAtPlayback) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawArrays(0x1234, 0, 1);
  glDrawElements(GL_POINTS, -1, GL_UNSIGNED_INT, nullptr);
  glEndList();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glCallList(list);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
}

}  // namespace
}  // namespace candela::gl
