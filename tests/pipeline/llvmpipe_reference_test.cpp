// Pixel values recorded from Mesa llvmpipe (Mesa 22.3, OSMesa, one-off probe
// programs linked with -lOSMesa, read back with glReadPixels and
// OSMesaGetDepthBuffer after glFinish): the pipeline must reproduce them.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;

Mat4 frustum(float l, float r, float b, float t, float n, float f) {
  Mat4 m;
  m(0, 0) = 2 * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2 * f * n / (f - n);
  m(3, 2) = -1;
  return m;
}

DrawState identity_state(int width, int height) {
  DrawState state;
  state.viewport = {0, 0, width, height, 0.0, 1.0};
  return state;
}

int byte(float v) {
  return static_cast<int>(v * 255.0f + 0.5f);
}

// glColor3f(1,0,0) (-1,-1), (0,1,0) (1,-1), (0,0,1) (-1,1) in a 16×16 buffer,
// row 3 as llvmpipe wrote it.
TEST(LlvmpipeReferenceTest, SmoothTriangleRowMatchesExactly) {
  TestTarget target(16, 16);
  Pipeline pipeline(1);
  testing::draw(pipeline, identity_state(16, 16), Primitive::kTriangles,
                {vertex(-1, -1, 0, {1, 0, 0, 1}), vertex(1, -1, 0, {0, 1, 0, 1}),
                 vertex(-1, 1, 0, {0, 0, 1, 1})},
                target);
  const int expected[16][3] = {{191, 8, 56},  {175, 24, 56}, {159, 40, 56}, {143, 56, 56},
                               {128, 72, 56}, {112, 88, 56}, {96, 104, 56}, {80, 120, 56},
                               {64, 135, 56}, {48, 151, 56}, {32, 167, 56}, {16, 183, 56},
                               {0, 0, 0},     {0, 0, 0},     {0, 0, 0},     {0, 0, 0}};
  for (int x = 0; x < 16; ++x) {
    const Vec4 c = target.color(x, 3);
    EXPECT_EQ(byte(c.x), expected[x][0]) << x;
    EXPECT_EQ(byte(c.y), expected[x][1]) << x;
    EXPECT_EQ(byte(c.z), expected[x][2]) << x;
  }
}

// A perspective triangle (glFrustum(-1,1,-1,1,1,10)) with a 24-bit depth
// buffer: {x, y, r, g, b, depth} at sampled pixels, as llvmpipe wrote them.
// Colours (perspective-correct planes of c/w and 1/w) match exactly; depth
// within two units of 2^-24 (llvmpipe evaluates the plane in float, we in
// double).
TEST(LlvmpipeReferenceTest, PerspectiveTriangleColoursAndDepth) {
  TestTarget target(32, 32, 24);
  DrawState state = identity_state(32, 32);
  state.projection = frustum(-1, 1, -1, 1, 1, 10);
  state.depth_test_enabled = true;
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles,
                {vertex(-1, -1, -1.2f, {1, 0, 0, 1}), vertex(6, -1, -8, {0, 1, 0, 1}),
                 vertex(-1, 3, -3, {0, 0, 1, 1})},
                target);
  const unsigned expected[][6] = {
      {5, 5, 244, 4, 7, 4896846},      {5, 10, 222, 1, 32, 5896850},
      {10, 10, 215, 14, 25, 8055590},  {15, 10, 206, 34, 15, 10214330},
      {10, 15, 183, 12, 60, 9055594},  {15, 15, 163, 34, 59, 11214334},
      {20, 15, 126, 73, 57, 13373074}, {25, 15, 37, 166, 52, 15531814},
      {10, 20, 143, 9, 103, 10055599}, {15, 20, 106, 33, 116, 12214339},
      {20, 20, 32, 81, 142, 14373079}, {10, 25, 93, 6, 157, 11055603},
      {15, 25, 29, 33, 194, 13214343}, {10, 30, 27, 1, 227, 12055608},
      {0, 0, 0, 0, 0, 16777215},       {20, 10, 0, 0, 0, 16777215},
      {30, 15, 0, 0, 0, 16777215},     {25, 20, 0, 0, 0, 16777215},
  };
  for (const auto& e : expected) {
    const int x = static_cast<int>(e[0]), y = static_cast<int>(e[1]);
    const Vec4 c = target.color(x, y);
    EXPECT_EQ(byte(c.x), static_cast<int>(e[2])) << x << "," << y;
    EXPECT_EQ(byte(c.y), static_cast<int>(e[3])) << x << "," << y;
    EXPECT_EQ(byte(c.z), static_cast<int>(e[4])) << x << "," << y;
    EXPECT_LE(std::abs(static_cast<int64_t>(target.depth(x, y)) - static_cast<int64_t>(e[5])), 2)
        << x << "," << y;
  }
}

}  // namespace
}  // namespace candela::pipeline
