// Fog where Candela follows the spec and Mesa does not (so the conformance
// suite leaves it out): bitmaps fogged by the raster distance (§3.7, §3.10)
// and negative fog coordinates used as given, not their absolute value.
#include <gtest/gtest.h>

#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

class FogTest : public OsmesaTest {
 protected:
  FogTest() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const GLfloat blue[4] = {0, 0, 1, 1};
    glFogfv(GL_FOG_COLOR, blue);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    glEnable(GL_FOG);
  }
  int red(int x, int y) { return buffer[4 * (y * kWidth + x)]; }
  int blue(int x, int y) { return buffer[4 * (y * kWidth + x) + 2]; }
};

TEST_F(FogTest, BitmapFragmentsAreFoggedByTheRasterDistance) {
  glColor3f(1, 0, 0);
  glRasterPos3f(0, 0, 0.5f);  // identity matrices: eye distance 0.5, f = 0.95
  const GLubyte bits[4] = {0xFF, 0, 0, 0};
  glBitmap(8, 1, 0, 0, 0, 0, bits);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogCoordf(7.5f);  // f = 0.25
  glWindowPos2i(0, 1);
  glBitmap(8, 1, 0, 0, 0, 0, bits);
  glFinish();
  EXPECT_NEAR(red(9, 4), 242, 1);  // at window (8, 4): 0.95 · 255
  EXPECT_NEAR(blue(9, 4), 13, 1);
  EXPECT_NEAR(red(1, 1), 64, 1);  // 0.25 · 255
  EXPECT_NEAR(blue(1, 1), 191, 1);
  EXPECT_EQ(error(), GL_NO_ERROR);
}

TEST_F(FogTest, NegativeFogCoordinatesAreUsedAsGiven) {
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogCoordf(-5);  // LINEAR: f = (10 + 5) / 10, clamped to 1: no fog
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  glFinish();
  EXPECT_EQ(red(3, 3), 255);
  EXPECT_EQ(blue(3, 3), 0);
}

TEST_F(FogTest, ErrorsAndClamping) {
  glFogf(GL_FOG_DENSITY, -1);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glFogi(GL_FOG_MODE, GL_LESS);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glFogi(GL_FOG_COORD_SRC, GL_LINEAR);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  glFogf(0x1234, 1);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  const GLfloat wild[4] = {2, -1, 0.5f, 7};
  glFogfv(GL_FOG_COLOR, wild);
  GLfloat color[4];
  glGetFloatv(GL_FOG_COLOR, color);
  EXPECT_EQ(color[0], 1.0f);
  EXPECT_EQ(color[1], 0.0f);
  EXPECT_EQ(color[2], 0.5f);
  glBegin(GL_POINTS);
  glFogf(GL_FOG_START, 3);
  glFogCoordf(2);  // legal inside glBegin/glEnd
  glEnd();
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  EXPECT_EQ(get_float(GL_FOG_START), 0.0f);
  EXPECT_EQ(get_float(GL_CURRENT_FOG_COORD), 2.0f);
}

}  // namespace
}  // namespace candela::gl::testing
