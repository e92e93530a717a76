// Display lists through the C API: naming, compile vs compile-and-execute,
// glCallLists of every type with glListBase, nesting, deletion, copies of
// pointer arguments, and errors (Mesa's behaviour where the spec is silent).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "gl/display_lists.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using testing::GlTest;
using ListsTest = GlTest;

TEST_F(ListsTest, GenListsReservesConsecutiveNames) {
  EXPECT_EQ(glGenLists(0), 0u);
  const GLuint first = glGenLists(3);
  EXPECT_EQ(first, 1u);
  for (GLuint name = first; name < first + 3; ++name)
    EXPECT_TRUE(glIsList(name)) << name;  // Mesa: a generated name is a list
  EXPECT_FALSE(glIsList(first + 3));
  EXPECT_FALSE(glIsList(0));
  EXPECT_EQ(glGenLists(2), 4u);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_EQ(glGenLists(-1), 0u);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
}

TEST_F(ListsTest, GenListsFindsAGapBelowTheTopName) {
  glNewList(std::numeric_limits<GLuint>::max(), GL_COMPILE);
  glEndList();
  const GLuint first = glGenLists(5);
  EXPECT_EQ(first, 1u);
  EXPECT_TRUE(glIsList(5));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, CompileRecordsWithoutExecuting) {
  glColor3f(0, 0, 0);
  glNewList(7, GL_COMPILE);
  glColor3f(1, 0, 0);
  EXPECT_EQ(context.state.current.color, Vec4(0, 0, 0, 1));
  glEndList();
  EXPECT_TRUE(glIsList(7));
  glCallList(7);
  EXPECT_EQ(context.state.current.color, Vec4(1, 0, 0, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, CompileAndExecuteDoesBoth) {
  glNewList(3, GL_COMPILE_AND_EXECUTE);
  glColor3f(0, 1, 0);
  EXPECT_EQ(context.state.current.color, Vec4(0, 1, 0, 1));
  glEndList();
  glColor3f(0, 0, 0);
  glCallList(3);
  EXPECT_EQ(context.state.current.color, Vec4(0, 1, 0, 1));
}

TEST_F(ListsTest, ListsDrawGeometry) {
  glNewList(1, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glVertex2f(1, 0);
  glVertex2f(0, 1);
  glEnd();
  glEndList();
  EXPECT_TRUE(draws.empty());
  glCallList(1);
  glCallList(1);
  ASSERT_EQ(draws.size(), 2u);
  EXPECT_EQ(draws[1].primitive, pipeline::Primitive::kTriangles);
  ASSERT_EQ(draws[1].vertices.size(), 3u);
  EXPECT_EQ(draws[1].vertices[2].position, Vec4(0, 1, 0, 1));
  EXPECT_EQ(draws[1].vertices[2].color, Vec4(1, 0, 0, 1));
}

TEST_F(ListsTest, CallListIsLegalInsideBeginEnd) {
  glNewList(2, GL_COMPILE);
  glVertex2f(5, 6);
  glVertex2f(7, 8);
  glEndList();
  glBegin(GL_LINES);
  glCallList(2);
  const GLubyte name = 2;
  glCallLists(1, GL_UNSIGNED_BYTE, &name);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices.size(), 4u);
}

TEST_F(ListsTest, NewListAndEndListErrors) {
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glNewList(1, 0x1234);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glNewList(0, 0x1234);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);  // the name first (Mesa)
  EXPECT_FALSE(context.lists.is_compiling());
  glEndList();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);

  glNewList(1, GL_COMPILE);
  glNewList(2, GL_COMPILE);  // already compiling: list 1 goes on
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glNewList(0, 0x1234);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);  // compiling wins (Mesa)
  EXPECT_EQ(context.lists.compiling_name, 1u);
  glColor3f(0.5f, 0.5f, 0.5f);
  glEndList();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_TRUE(glIsList(1));
  EXPECT_FALSE(glIsList(2));
  EXPECT_EQ(context.lists.lists.at(1).commands.size(), 1u);
}

TEST_F(ListsTest, ListCommandsAreErrorsInsideBeginEnd) {
  glNewList(9, GL_COMPILE);
  glEndList();
  glBegin(GL_POINTS);
  glNewList(10, GL_COMPILE);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEndList();
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(glGenLists(1), 0u);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(glIsList(9), GL_FALSE);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glDeleteLists(9, 1);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glListBase(4);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  glEnd();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_TRUE(glIsList(9));
  EXPECT_EQ(context.lists.list_base, 0u);
  EXPECT_FALSE(context.lists.is_compiling());
}

TEST_F(ListsTest, ErrorsOfRecordedCommandsAppearAtPlayback) {
  glNewList(1, GL_COMPILE);
  glBegin(0x1234);
  glEnd();
  glEndList();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glCallList(1);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);  // then glEnd's error is not kept
  glNewList(2, GL_COMPILE);
  glCallLists(1, 0x1234, nullptr);
  glEndList();
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glCallList(2);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
}

TEST_F(ListsTest, CommandsNeverCompiledExecuteDuringCompilation) {
  glNewList(1, GL_COMPILE);
  const GLuint generated = glGenLists(2);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEndList();
  EXPECT_EQ(generated, 1u);  // list 1 is not a name in use until glEndList (Mesa: 1 too)
  EXPECT_TRUE(glIsList(2));
  EXPECT_TRUE(context.client.arrays.vertex.enabled);
  EXPECT_TRUE(context.lists.lists.at(1).commands.empty());
}

// Lists base + i set the colour's red to i / 255 and green to i / 65280.
class CallListsTest : public ListsTest {
 public:
  CallListsTest() {
    base = glGenLists(300);
    for (GLuint i = 0; i < 300; ++i) {
      glNewList(base + i, GL_COMPILE);
      glColor3ub(static_cast<GLubyte>(i % 256), static_cast<GLubyte>(i / 256), 0);
      glEndList();
    }
    glListBase(base);
  }
  // The list last called, from the current colour.
  int last_called() const {
    const Vec4 c = context.state.current.color;
    return static_cast<int>(c.x * 255.0f + 0.5f) + 256 * static_cast<int>(c.y * 255.0f + 0.5f);
  }
  // The lists called, in order, by one glCallLists.
  template <class T>
  std::vector<int> called(GLenum type, const std::vector<T>& names) {
    std::vector<int> result;
    const size_t bytes_per_name = type == GL_2_BYTES   ? 2
                                  : type == GL_3_BYTES ? 3
                                  : type == GL_4_BYTES ? 4
                                                       : 1;
    const auto count = static_cast<GLsizei>(names.size() / bytes_per_name);
    const GLuint recorder = glGenLists(1);
    glNewList(recorder, GL_COMPILE);
    glCallLists(count, type, names.data());
    glEndList();
    // Run the decoded offsets one by one to see each list called.
    const std::vector<GLuint> offsets = decode_call_lists(count, type, names.data());
    for (GLuint offset : offsets) {
      glColor3f(1, 1, 1);
      call_list(context, context.lists.list_base + offset);
      result.push_back(last_called());
    }
    glColor3f(1, 1, 1);
    glCallList(recorder);  // and the real glCallLists ends on the last one
    EXPECT_EQ(last_called(), result.empty() ? 255 + 256 * 255 : result.back());
    return result;
  }
  GLuint base = 0;
};

TEST_F(CallListsTest, EveryNameType) {
  EXPECT_EQ(called<GLbyte>(GL_BYTE, {0, 5, 127}), (std::vector<int>{0, 5, 127}));
  EXPECT_EQ(called<GLubyte>(GL_UNSIGNED_BYTE, {200, 255}), (std::vector<int>{200, 255}));
  EXPECT_EQ(called<GLshort>(GL_SHORT, {299, 1}), (std::vector<int>{299, 1}));
  EXPECT_EQ(called<GLushort>(GL_UNSIGNED_SHORT, {256, 3}), (std::vector<int>{256, 3}));
  EXPECT_EQ(called<GLint>(GL_INT, {260, 0}), (std::vector<int>{260, 0}));
  EXPECT_EQ(called<GLuint>(GL_UNSIGNED_INT, {17, 298}), (std::vector<int>{17, 298}));
  // Floats are truncated toward zero (Mesa: 2.7 → 2, -0.5 → 0).
  EXPECT_EQ(called<GLfloat>(GL_FLOAT, {2.7f, -0.5f, 270.9f}), (std::vector<int>{2, 0, 270}));
  // 2/3/4 bytes: big-endian names (Mesa: {1,2} → 258, {0,1,3} → 259, {0,0,1,4} → 260).
  EXPECT_EQ(called<GLubyte>(GL_2_BYTES, {1, 2, 0, 9}), (std::vector<int>{258, 9}));
  EXPECT_EQ(called<GLubyte>(GL_3_BYTES, {0, 1, 3}), (std::vector<int>{259}));
  EXPECT_EQ(called<GLubyte>(GL_4_BYTES, {0, 0, 1, 4, 0, 0, 0, 8}), (std::vector<int>{260, 8}));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(CallListsTest, ListBaseOffsetsSignedAndWrapping) {
  glListBase(base + 3);
  const GLbyte minus_one = -1;
  glCallLists(1, GL_BYTE, &minus_one);  // base + 3 - 1 (Mesa)
  EXPECT_EQ(last_called(), 2);
  glListBase(base + 10);
  const GLuint wrap = 0xFFFFFFFFu;  // base + 10 + (2^32 - 1) = base + 9
  glCallLists(1, GL_UNSIGNED_INT, &wrap);
  EXPECT_EQ(last_called(), 9);
  const GLfloat nan = std::numeric_limits<float>::quiet_NaN();
  glColor3f(1, 1, 1);
  glCallLists(1, GL_FLOAT, &nan);  // INT_MIN offset: no such list
  EXPECT_EQ(context.state.current.color, Vec4(1, 1, 1, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(CallListsTest, ListBaseIsRecordedInLists) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glListBase(base + 100);
  const GLubyte five = 5;
  glCallLists(1, GL_UNSIGNED_BYTE, &five);
  glEndList();
  EXPECT_EQ(context.lists.list_base, base);
  glCallList(list);
  EXPECT_EQ(last_called(), 105);
  EXPECT_EQ(context.lists.list_base, base + 100);
}

TEST_F(CallListsTest, CallListsErrors) {
  glCallLists(-1, GL_BYTE, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  glCallLists(0, 0x1234, nullptr);  // the type is checked even for n = 0 (Mesa)
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glCallLists(-1, 0x1234, nullptr);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  glCallLists(3, GL_INT, nullptr);  // nothing to read: nothing happens
  glCallLists(0, GL_INT, nullptr);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, NestingDeeperThanTheLimitIsIgnored) {
  // List k sets red to k / 255 and calls list k + 1 (Mesa ends on 63).
  constexpr int kChain = 80;
  const GLuint base = glGenLists(kChain);
  for (int k = 0; k < kChain; ++k) {
    glNewList(base + k, GL_COMPILE);
    glColor3ub(static_cast<GLubyte>(k), 0, 0);
    if (k + 1 < kChain) glCallList(base + k + 1);
    glEndList();
  }
  glCallList(base);
  EXPECT_EQ(context.state.current.color.x * 255.0f, static_cast<float>(kMaxListNesting - 1));
  EXPECT_EQ(context.lists.call_depth, 0);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glCallList(base + kChain - kMaxListNesting);  // exactly the limit: reaches the end
  EXPECT_EQ(context.state.current.color.x * 255.0f, static_cast<float>(kChain - 1));
}

TEST_F(ListsTest, AListCallingItselfStops) {
  glNewList(1, GL_COMPILE);
  glBegin(GL_POINTS);
  glVertex2f(0, 0);
  glEnd();
  glCallList(1);
  glEndList();
  glCallList(1);
  EXPECT_EQ(draws.size(), static_cast<size_t>(kMaxListNesting));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, ReplacingAListWhileCompilingItCallsTheOldOne) {
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glEndList();
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glColor3f(0, 0, 0);
  glCallList(1);  // the old list 1 runs now: red
  EXPECT_EQ(context.state.current.color, Vec4(1, 0, 0, 1));
  glEndList();
  glCallList(1);  // the new list: black, then itself to the nesting limit
  EXPECT_EQ(context.state.current.color, Vec4(0, 0, 0, 1));
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, DeleteLists) {
  const GLuint first = glGenLists(10);
  glDeleteLists(first + 2, 3);
  EXPECT_TRUE(glIsList(first + 1));
  EXPECT_FALSE(glIsList(first + 2));
  EXPECT_FALSE(glIsList(first + 4));
  EXPECT_TRUE(glIsList(first + 5));
  glDeleteLists(first, 0);
  glDeleteLists(0, 1);
  glDeleteLists(12345, 7);  // names never used: fine
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  glDeleteLists(first, -1);
  EXPECT_EQ(take_error(), GL_INVALID_VALUE);
  EXPECT_TRUE(glIsList(first));
  // A huge range visits the lists, not the names.
  glDeleteLists(first + 6, std::numeric_limits<GLsizei>::max());
  EXPECT_TRUE(glIsList(first + 5));
  EXPECT_FALSE(glIsList(first + 6));
  EXPECT_FALSE(glIsList(first + 9));
  glCallList(first + 3);  // deleted: nothing
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

TEST_F(ListsTest, DeletingTheListBeingCompiledKeepsTheNewList) {
  glNewList(6, GL_COMPILE);
  glColor3f(0, 0, 1);
  glDeleteLists(6, 1);  // executed now; glEndList still stores list 6 (Mesa)
  glEndList();
  EXPECT_TRUE(glIsList(6));
  glCallList(6);
  EXPECT_EQ(context.state.current.color, Vec4(0, 0, 1, 1));
}

TEST_F(ListsTest, PointerArgumentsAreCopiedWhenRecorded) {
  GLfloat color[3] = {0.1f, 0.2f, 0.3f};
  GLdouble vertex[4] = {1, 2, 3, 4};
  GLshort normal[3] = {100, 200, 300};
  GLint texcoord[2] = {7, 8};
  GLubyte names[2] = {2, 2};
  glNewList(2, GL_COMPILE);
  glColor3f(0.9f, 0.9f, 0.9f);
  glEndList();
  glNewList(1, GL_COMPILE);
  glColor3fv(color);
  glNormal3sv(normal);
  glTexCoord2iv(texcoord);
  glBegin(GL_POINTS);
  glVertex4dv(vertex);
  glEnd();
  glCallLists(2, GL_UNSIGNED_BYTE, names);
  glEndList();
  color[0] = 0.9f;
  vertex[0] = 100;
  normal[0] = 0;
  texcoord[0] = 0;
  names[0] = names[1] = 1;  // calling list 1 from list 1 twice would never end
  glCallList(1);
  ASSERT_EQ(draws.size(), 1u);
  EXPECT_EQ(draws[0].vertices[0].position, Vec4(1, 2, 3, 4));
  EXPECT_EQ(draws[0].vertices[0].color, Vec4(0.1f, 0.2f, 0.3f, 1));
  EXPECT_EQ(draws[0].vertices[0].texcoords[0], Vec4(7, 8, 0, 1));
  EXPECT_NE(draws[0].vertices[0].normal.x, 0.0f);
  // glCallLists recorded names {2, 2}.
  EXPECT_EQ(context.state.current.color, Vec4(0.9f, 0.9f, 0.9f, 1));
}

TEST_F(ListsTest, DecodeCallListsMatchesTheSpecTable) {
  EXPECT_EQ(call_lists_element_size(GL_3_BYTES), 3);
  EXPECT_EQ(call_lists_element_size(GL_DOUBLE), std::nullopt);
  const GLubyte bytes[4] = {0x12, 0x34, 0x56, 0x78};
  EXPECT_EQ(decode_call_lists(1, GL_4_BYTES, bytes), (std::vector<GLuint>{0x12345678u}));
  EXPECT_EQ(decode_call_lists(2, GL_2_BYTES, bytes), (std::vector<GLuint>{0x1234u, 0x5678u}));
  const GLshort shorts[2] = {-2, 3};
  EXPECT_EQ(decode_call_lists(2, GL_SHORT, shorts), (std::vector<GLuint>{0xFFFFFFFEu, 3u}));
  const GLfloat floats[3] = {1e30f, -1e30f, -3.9f};
  EXPECT_EQ(decode_call_lists(3, GL_FLOAT, floats),
            (std::vector<GLuint>{0x80000000u, 0x80000000u, 0xFFFFFFFDu}));
}

}  // namespace
}  // namespace candela::gl
