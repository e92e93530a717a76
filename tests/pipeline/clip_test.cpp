// Clipping through Pipeline::draw: triangles across each frustum plane, the
// near plane with vertices behind the eye, user clip planes (eye space), and
// robustness against NaN / huge coordinates.
#include "pipeline/clip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;

DrawState ndc_state(int size) {
  DrawState state;
  state.viewport = {0, 0, size, size, 0.0, 1.0};
  return state;
}

int lit_count(const TestTarget& t, int size) {
  int n = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) n += t.lit(x, y);
  return n;
}

// A triangle in NDC crossing one face of the view volume: what remains is
// its part on the inside, so pixels on the far side of the face stay clear
// and the inside part is drawn (z faces: the whole triangle is cut in z).
TEST(ClipTest, TrianglesAcrossEachFrustumPlane) {
  constexpr int kSize = 32;
  struct Case {
    std::array<Vec4, 3> v;
    int min_lit, max_lit;
  };
  const Case cases[] = {
      // Across x = ±1 and y = ±1: 5/9 of the triangle's 3 NDC² (256 pixels
      // per NDC²) is inside: 427 pixels.
      {{Vec4{0, -1, 0, 1}, Vec4{3, -1, 0, 1}, Vec4{0, 1, 0, 1}}, 415, 440},
      {{Vec4{0, -1, 0, 1}, Vec4{-3, -1, 0, 1}, Vec4{0, 1, 0, 1}}, 415, 440},
      {{Vec4{-1, 0, 0, 1}, Vec4{1, 0, 0, 1}, Vec4{-1, 3, 0, 1}}, 415, 440},
      {{Vec4{-1, 0, 0, 1}, Vec4{1, 0, 0, 1}, Vec4{-1, -3, 0, 1}}, 415, 440},
      // Across z = ±1: the part with |z| <= 1, 7/16 of 512 pixels = 224.
      {{Vec4{-1, -1, 0, 1}, Vec4{1, -1, 0, 1}, Vec4{-1, 1, 4, 1}}, 212, 236},
      {{Vec4{-1, -1, 0, 1}, Vec4{1, -1, 0, 1}, Vec4{-1, 1, -4, 1}}, 212, 236},
  };
  for (const Case& c : cases) {
    TestTarget target(kSize, kSize);
    Pipeline pipeline(1);
    std::vector<VertexInput> v;
    for (const Vec4& p : c.v) {
      VertexInput in;
      in.position = p;
      v.push_back(in);
    }
    testing::draw(pipeline, ndc_state(kSize), Primitive::kTriangles, v, target);
    const int lit = lit_count(target, kSize);
    EXPECT_GE(lit, c.min_lit);
    EXPECT_LE(lit, c.max_lit);
  }
}

// A triangle with a vertex behind the eye (w < 0) under a perspective
// projection: only the part in front of the near plane is drawn, with no
// wrap-around of the projected vertex.
TEST(ClipTest, NearPlaneAndBehindTheEye) {
  constexpr int kSize = 32;
  DrawState state = ndc_state(kSize);
  // glFrustum(-1, 1, -1, 1, 1, 100).
  Mat4 p;
  p(0, 0) = 1;
  p(1, 1) = 1;
  p(2, 2) = -101.0f / 99.0f;
  p(2, 3) = -200.0f / 99.0f;
  p(3, 2) = -1;
  state.projection = p;
  TestTarget target(kSize, kSize, 24);
  state.depth_test_enabled = true;
  Pipeline pipeline(1);
  // Vertices at eye z = -2 (visible) and z = +3 (behind the eye).
  testing::draw(pipeline, state, Primitive::kTriangles,
                {vertex(-1.5f, -1.5f, -2), vertex(0.5f, -1.5f, -2), vertex(-0.5f, 1.0f, 3)},
                target);
  // The front part is the strip between the two visible vertices (window
  // y = 4) and the near-plane crossings (y = 0)...
  EXPECT_TRUE(target.lit(8, 2));
  EXPECT_FALSE(target.lit(8, 5));
  // ...and nothing in the upper half, where the projection of the vertex
  // behind the eye would wrap to.
  for (int y = kSize / 2 + 2; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) EXPECT_FALSE(target.lit(x, y)) << x << "," << y;
  // Depth of drawn pixels is within [0, 1] of the near part.
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (target.lit(x, y)) {
        EXPECT_LT(target.depth(x, y), 0xFFFFFFu);
      }
}

// User clip planes are given in eye space: with a modelview translation, the
// plane stays where the eye sees it. Plane x_eye <= 0.25 (−x + 0.25 >= 0)
// with the object shifted right by 0.5.
TEST(ClipTest, UserClipPlaneInEyeSpace) {
  constexpr int kSize = 32;
  DrawState state = ndc_state(kSize);
  state.modelview(0, 3) = 0.5f;
  state.clip_planes[2] = {-1, 0, 0, 0.25f};
  state.clip_plane_enabled = 1u << 2;
  TestTarget target(kSize, kSize);
  Pipeline pipeline(1);
  testing::draw(
      pipeline, state, Primitive::kQuads,
      {vertex(-1.5f, -1, 0), vertex(0.5f, -1, 0), vertex(0.5f, 1, 0), vertex(-1.5f, 1, 0)}, target);
  // Eye x in [-1, 0.25] is drawn: window x in [0, 20).
  for (int x = 0; x < kSize; ++x) EXPECT_EQ(target.lit(x, 16), x < 20) << x;
}

TEST(ClipTest, UserPlaneUnderPerspectiveMatchesEyeSpaceTest) {
  // Clip space planes from eye planes: a point kept by one is kept by the
  // other (p_clip · (P e) == p_eye · e).
  DrawState state;
  Mat4 p;
  p(0, 0) = 1.5f;
  p(1, 1) = 2;
  p(0, 2) = 0.2f;
  p(2, 2) = -1.2f;
  p(2, 3) = -2.2f;
  p(3, 2) = -1;
  state.projection = p;
  state.clip_planes[0] = {0.3f, -0.7f, 0.2f, 0.4f};
  state.clip_plane_enabled = 1;
  const ClipPlanes planes = make_clip_planes(state);
  ASSERT_EQ(planes.count, 1);
  for (int i = 0; i < 50; ++i) {
    const Vec4 eye{std::sin(i * 1.0f) * 3, std::cos(i * 2.0f) * 3, -1.5f - i * 0.1f, 1};
    const float in_eye = dot(state.clip_planes[0], eye);
    const float in_clip = dot(planes.planes[0], p * eye);
    EXPECT_NEAR(in_eye, in_clip, 1e-4f);
  }
}

TEST(ClipTest, NonFiniteAndHugeCoordinatesDrawNothingOrStayInside) {
  constexpr int kSize = 16;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (float bad : {nan, inf, -inf, 1e30f, -1e30f}) {
    for (Primitive primitive :
         {Primitive::kTriangles, Primitive::kLines, Primitive::kPoints, Primitive::kPolygon}) {
      TestTarget target(kSize, kSize, 16);
      Pipeline pipeline(2);
      DrawState state = ndc_state(kSize);
      state.depth_test_enabled = true;
      testing::draw(pipeline, state, primitive,
                    {vertex(bad, 0, 0), vertex(1, bad, 0), vertex(-1, 1, bad), vertex(0, 0, 0)},
                    target);
      SUCCEED();  // no crash, no write outside (ASan checks the latter)
    }
  }
}

}  // namespace
}  // namespace candela::pipeline
