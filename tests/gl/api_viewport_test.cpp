// glViewport, glDepthRange, glClipPlane / glGetClipPlane.
#include <gtest/gtest.h>

#include "core/transform.hpp"
#include "osmesa_fixture.hpp"

namespace candela::gl::testing {
namespace {

using ViewportTest = OsmesaTest;

TEST_F(ViewportTest, ViewportClampsToTheMaximumAndRejectsNegativeSizes) {
  glViewport(-5, 7, 100000, 3);
  GLint v[4];
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], -5);
  EXPECT_EQ(v[1], 7);
  EXPECT_EQ(v[2], 16384);
  EXPECT_EQ(v[3], 3);
  glViewport(0, 0, -1, 5);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glViewport(0, 0, 5, -1);
  EXPECT_EQ(error(), GL_INVALID_VALUE);
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[2], 16384);
  // Mesa clamps the origin to its viewport bounds, [-32768, 32767].
  glViewport(INT32_MAX, INT32_MIN, 10, 10);
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], 32767);
  EXPECT_EQ(v[1], -32768);
}

TEST_F(ViewportTest, DepthRangeIsClamped) {
  glDepthRange(-1.0, 0.75);
  GLdouble d[2];
  glGetDoublev(GL_DEPTH_RANGE, d);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_EQ(d[1], 0.75);
  glDepthRange(NAN, 2.0);
  glGetDoublev(GL_DEPTH_RANGE, d);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_EQ(d[1], 1.0);
  glDepthRange(0.9, 0.1);  // reversed ranges are fine
  glGetDoublev(GL_DEPTH_RANGE, d);
  EXPECT_EQ(d[0], static_cast<double>(0.9f)) << "Mesa keeps the range in floats";
}

TEST_F(ViewportTest, ClipPlaneIsStoredInEyeCoordinates) {
  // Object plane x = 1 (−x + 1 ≥ 0) under a translation by 2 in x is the
  // eye plane x = 3: (−1, 0, 0, 3).
  glTranslatef(2, 0, 0);
  const GLdouble plane[4] = {-1, 0, 0, 1};
  glClipPlane(GL_CLIP_PLANE2, plane);
  GLdouble eye[4];
  glGetClipPlane(GL_CLIP_PLANE2, eye);
  EXPECT_DOUBLE_EQ(eye[0], -1);
  EXPECT_DOUBLE_EQ(eye[1], 0);
  EXPECT_DOUBLE_EQ(eye[3], 3);
  // A point on the object plane lies on the eye plane after the transform.
  glLoadIdentity();
  glRotatef(90, 0, 0, 1);
  glScalef(2, 2, 2);
  const GLdouble tilted[4] = {1, 2, 3, 4};
  glClipPlane(GL_CLIP_PLANE0, tilted);
  glGetClipPlane(GL_CLIP_PLANE0, eye);
  Mat4 m = rotate(90, {0, 0, 1}) * scale({2, 2, 2});
  for (Vec3 p : {Vec3{-4, 0, 0}, Vec3{0, -2, 0}, Vec3{1, 1, -7.0f / 3}}) {
    Vec4 e = transform_point(m, p);
    EXPECT_NEAR(eye[0] * e.x + eye[1] * e.y + eye[2] * e.z + eye[3] * e.w, 0.0, 1e-5);
  }
  // Initial planes are zero.
  glGetClipPlane(GL_CLIP_PLANE5, eye);
  EXPECT_EQ(eye[0], 0);
  EXPECT_EQ(eye[3], 0);
}

TEST_F(ViewportTest, ClipPlaneErrors) {
  const GLdouble plane[4] = {1, 0, 0, 0};
  glClipPlane(GL_CLIP_PLANE0 + 8, plane);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  GLdouble eye[4];
  glGetClipPlane(GL_CLIP_PLANE0 - 1, eye);
  EXPECT_EQ(error(), GL_INVALID_ENUM);
  context().begin_end.active = true;
  glClipPlane(GL_CLIP_PLANE0, plane);
  glGetClipPlane(GL_CLIP_PLANE0, eye);
  glViewport(0, 0, 1, 1);
  glDepthRange(0, 0);
  context().begin_end.active = false;
  EXPECT_EQ(error(), GL_INVALID_OPERATION);
  glGetClipPlane(GL_CLIP_PLANE0, eye);
  EXPECT_EQ(eye[0], 0) << "the plane was not set";
  EXPECT_EQ(get_integer(GL_VIEWPORT + 0), 0);
}

}  // namespace
}  // namespace candela::gl::testing
