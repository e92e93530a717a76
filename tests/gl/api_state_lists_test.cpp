// The state commands with the real glBegin/glEnd and display lists: which
// commands a list records (spec §5.4) and the errors between glBegin and
// glEnd.
#include <gtest/gtest.h>

#include <functional>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using StateListsTest = OsmesaTest;

TEST_F(StateListsTest, EveryStateCommandIsAnErrorBetweenBeginAndEnd) {
  const GLdouble plane[4] = {1, 0, 0, 0};
  GLubyte stipple[128] = {};
  unsigned char pixels[16];
  GLint value;
  const std::function<void()> commands[] = {
      [] { glEnable(GL_DEPTH_TEST); },
      [] { glIsEnabled(GL_DEPTH_TEST); },
      [&] { glGetIntegerv(GL_VIEWPORT, &value); },
      [] { glMatrixMode(GL_PROJECTION); },
      [] { glLoadIdentity(); },
      [] { glFrustum(-1, 1, -1, 1, 1, 2); },
      [] { glPushMatrix(); },
      [] { glViewport(0, 0, 1, 1); },
      [&] { glClipPlane(GL_CLIP_PLANE0, plane); },
      [] { glShadeModel(GL_FLAT); },
      [] { glPointSize(2); },
      [&] { glPolygonStipple(stipple); },
      [&] { glGetPolygonStipple(stipple); },
      [] { glHint(GL_FOG_HINT, GL_NICEST); },
      [] { glDepthFunc(GL_ALWAYS); },
      [] { glScissor(0, 0, 1, 1); },
      [] { glClear(GL_COLOR_BUFFER_BIT); },
      [] { glDrawBuffer(GL_FRONT); },
      [] { glPixelStorei(GL_PACK_ALIGNMENT, 1); },
      [&] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels); },
      [] { glPushAttrib(GL_ALL_ATTRIB_BITS); },
      [] { glPopAttrib(); },
      [] { glFlush(); },
      [] { glFinish(); },
      [] { glGetString(GL_VENDOR); },
  };
  int index = 0;
  for (const auto& command : commands) {
    glBegin(GL_TRIANGLES);
    command();
    glEnd();
    EXPECT_EQ(error(), GL_INVALID_OPERATION) << "command " << index;
    EXPECT_EQ(error(), GL_NO_ERROR) << "glEnd itself is fine, command " << index;
    ++index;
  }
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(get_integer(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(get_integer(GL_ATTRIB_STACK_DEPTH), 0);
}

TEST_F(StateListsTest, ListsRecordStateCommandsButNotQueriesOrClientState) {
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  EXPECT_EQ(get_integer(GL_LIST_INDEX), static_cast<GLint>(list));
  EXPECT_EQ(get_integer(GL_LIST_MODE), GL_COMPILE);
  glEnable(GL_CULL_FACE);
  glLineWidth(3);
  glTranslatef(1, 2, 3);
  glPushAttrib(GL_LINE_BIT);
  glLineWidth(5);
  glPopAttrib();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);  // client state: executed, not recorded
  glEndList();
  EXPECT_EQ(error(), GL_NO_ERROR);
  EXPECT_FALSE(glIsEnabled(GL_CULL_FACE)) << "GL_COMPILE only records";
  EXPECT_EQ(get_float(GL_LINE_WIDTH), 1.0f);
  EXPECT_EQ(get_integer(GL_PACK_ALIGNMENT), 2);
  EXPECT_NE(buffer[0], 255);

  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glCallList(list);
  EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
  EXPECT_EQ(get_float(GL_LINE_WIDTH), 3.0f);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[13], 2.0f);
  EXPECT_EQ(get_integer(GL_PACK_ALIGNMENT), 4);
  glFinish();
  EXPECT_EQ(buffer[0], 255);
  EXPECT_EQ(buffer[1], 0);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(StateListsTest, ErrorsOfRecordedCommandsAppearAtPlayback) {
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glEnable(0x1234);
  glEndList();
  EXPECT_EQ(error(), GL_NO_ERROR);
  glCallList(list);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
}

}  // namespace
}  // namespace candela::gl::testing
