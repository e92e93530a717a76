// Selection and feedback where the spec and Mesa part (the conformance
// programs select_picking, feedback_tokens and select_feedback_state
// compare the rest with Mesa): the spec's behaviour is checked here.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "gl/selection.hpp"
#include "gl_fixture.hpp"

namespace candela::gl::testing {
namespace {

class SelectFeedbackTest : public GlTest {
 public:
  SelectFeedbackTest() { glViewport(0, 0, 64, 48); }

  static void triangle(float z) {
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, z);
    glVertex3f(0.5f, -0.5f, z);
    glVertex3f(0.0f, 0.5f, z);
    glEnd();
  }

  std::array<GLuint, 128> selection{};
  std::array<GLfloat, 256> feedback{};
};

TEST(HitDepth, ScalesByTwoToTheThirtyTwoMinusOneInFloatAndTruncates) {
  EXPECT_EQ(scale_hit_depth(0.0f), 0u);
  EXPECT_EQ(scale_hit_depth(0.5f), 2147483648u);
  EXPECT_EQ(scale_hit_depth(0.65f), 2791728640u);  // Mesa's value (float product, truncated)
  EXPECT_EQ(scale_hit_depth(1e-9f), 4u);           // 4.29…: truncated
  // §5.2: 1 maps to 2^32 − 1 (Mesa's cast of 4294967296.0f gives 0 there).
  EXPECT_EQ(scale_hit_depth(1.0f), 4294967295u);
  EXPECT_EQ(scale_hit_depth(std::nextafter(1.0f, 0.0f)), 4294967040u);
  EXPECT_EQ(scale_hit_depth(std::numeric_limits<float>::quiet_NaN()), 0u);
  EXPECT_EQ(scale_hit_depth(-0.0f), 0u);
}

TEST_F(SelectFeedbackTest, HitAtTheFarPlaneIsTheLargestDepth) {
  glSelectBuffer(64, selection.data());
  glRenderMode(GL_SELECT);
  glPushName(1);
  triangle(1.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(selection[0], 1u);
  EXPECT_EQ(selection[1], 4294967295u);
  EXPECT_EQ(selection[2], 4294967295u);
  EXPECT_EQ(selection[3], 1u);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_TRUE(draws.empty());  // nothing reached the pipeline
}

// §2.5: a command in error has no effect, so glRenderMode(GL_SELECT) before
// any glSelectBuffer leaves the mode as it was (Mesa enters the mode).
TEST_F(SelectFeedbackTest, RenderModeWithoutABufferIsIgnored) {
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(context.render_mode.mode, GLenum{GL_RENDER});
  EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  EXPECT_EQ(context.render_mode.mode, GLenum{GL_RENDER});
}

// A buffer of size 0 is still a buffer (§5.2: glSelectBuffer was called):
// the first record overflows it.
TEST_F(SelectFeedbackTest, EmptyBufferOverflowsAtTheFirstHit) {
  glSelectBuffer(0, selection.data());
  glRenderMode(GL_SELECT);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  glFeedbackBuffer(0, GL_2D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  EXPECT_EQ(glRenderMode(GL_RENDER), 0);  // nothing written: no overflow
}

// A bad mode changes nothing: the hits so far stay for the next change.
TEST_F(SelectFeedbackTest, BadModeKeepsThePendingHits) {
  glSelectBuffer(64, selection.data());
  glRenderMode(GL_SELECT);
  glPushName(4);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(0x1234), 0);
  EXPECT_EQ(take_error(), GL_INVALID_ENUM);
  EXPECT_EQ(context.render_mode.mode, GLenum{GL_SELECT});
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(selection[3], 4u);
}

// An overflowing glPushName or underflowing glPopName has no effect: it
// writes no record either (Mesa writes the pending one first).
TEST_F(SelectFeedbackTest, NameStackErrorsWriteNoRecord) {
  glSelectBuffer(128, selection.data());
  glRenderMode(GL_SELECT);
  triangle(0.0f);
  glPopName();
  EXPECT_EQ(take_error(), GL_STACK_UNDERFLOW);
  glLoadName(3);
  EXPECT_EQ(take_error(), GL_INVALID_OPERATION);
  for (GLuint i = 0; i < 64; ++i) glPushName(i);  // writes the record (0 names) once
  EXPECT_EQ(take_error(), GL_NO_ERROR);
  triangle(-1.0f);
  glPushName(64);
  EXPECT_EQ(take_error(), GL_STACK_OVERFLOW);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(selection[0], 0u);   // the first record: no names
  EXPECT_EQ(selection[3], 64u);  // the second: both triangles, 64 names
  EXPECT_EQ(selection[4], 0u);
  EXPECT_EQ(selection[5], 2147483648u);
  EXPECT_EQ(selection[6 + 63], 63u);
}

// §3.4.2: the line stipple restarts at glBegin and before each GL_LINES
// segment: feedback says so with GL_LINE_RESET_TOKEN (Mesa never does for
// lines).
TEST_F(SelectFeedbackTest, LineResetTokensWhereTheStippleRestarts) {
  glFeedbackBuffer(256, GL_2D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_LINES);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0.5f);
  glVertex2f(0.5f, -0.5f);
  glEnd();
  glBegin(GL_LINE_STRIP);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0.5f);
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 4 * 5);
  EXPECT_EQ(feedback[0], float{GL_LINE_RESET_TOKEN});
  EXPECT_EQ(feedback[5], float{GL_LINE_RESET_TOKEN});
  EXPECT_EQ(feedback[10], float{GL_LINE_RESET_TOKEN});
  EXPECT_EQ(feedback[15], float{GL_LINE_TOKEN});
  EXPECT_EQ(feedback[16], 48.0f);  // from (0.5, 0.5)
  EXPECT_EQ(feedback[17], 36.0f);
}

// Edge flags (§2.6.2) choose the outline's edges and points.
TEST_F(SelectFeedbackTest, EdgeFlagsChooseOutlineEdges) {
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glFeedbackBuffer(256, GL_2D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.5f, -0.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(0.5f, -0.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(0.0f, 0.5f);
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 6);
  EXPECT_EQ(feedback[0], float{GL_POINT_TOKEN});
  EXPECT_EQ(feedback[1], 16.0f);
  EXPECT_EQ(feedback[3], float{GL_POINT_TOKEN});
  EXPECT_EQ(feedback[4], 32.0f);
  EXPECT_EQ(feedback[5], 36.0f);
}

// Polygon offset (§3.5.5) moves the depth of fragments; feedback returns
// vertices, so their window z stays (Mesa's draw module adds the offset).
TEST_F(SelectFeedbackTest, PolygonOffsetLeavesFeedbackDepth) {
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(4.0f, 100.0f);
  glFeedbackBuffer(256, GL_3D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0.0f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.0f, 0.5f, 0.0f);
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 2 + 3 * 3);
  EXPECT_EQ(feedback[4], 0.5f);
  EXPECT_EQ(feedback[7], 0.75f);
  EXPECT_EQ(feedback[10], 0.5f);
}

// Nothing is drawn in selection or feedback mode, glClear included.
TEST_F(SelectFeedbackTest, NoDrawsReachThePipeline) {
  glSelectBuffer(64, selection.data());
  glRenderMode(GL_SELECT);
  triangle(0.0f);
  glRectf(0, 0, 1, 1);
  glRenderMode(GL_RENDER);
  glFeedbackBuffer(256, GL_3D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 2 + 3 * 3);
  EXPECT_TRUE(draws.empty());
  triangle(0.0f);
  EXPECT_EQ(draws.size(), 1u);
}

// Name commands and glPassThrough are compiled (§5.4); glRenderMode and the
// buffer commands run at once, even under GL_COMPILE.
TEST_F(SelectFeedbackTest, DisplayListsCompileNamesButNotModes) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glFeedbackBuffer(256, GL_2D, feedback.data());
  glRenderMode(GL_FEEDBACK);
  glPassThrough(7.0f);
  glEndList();
  EXPECT_EQ(context.render_mode.mode, GLenum{GL_FEEDBACK});
  glCallList(list);
  glCallList(list);
  EXPECT_EQ(glRenderMode(GL_RENDER), 4);
  EXPECT_EQ(feedback[0], float{GL_PASS_THROUGH_TOKEN});
  EXPECT_EQ(feedback[3], 7.0f);
  EXPECT_EQ(take_error(), GL_NO_ERROR);
}

}  // namespace
}  // namespace candela::gl::testing
