// Whole scenes compared with Mesa llvmpipe (Mesa 22.3 OSMesa, 96×80 RGBA,
// 24-bit depth, recorded by a one-off probe program with the same matrices
// and vertices through glLoadMatrixf / glBegin): the number of pixels lit
// must be equal and the sums of the colour channels within a few units.
// Scenes: a perspective GL_POLYGON and triangles crossing the near plane,
// smooth; the same with a user clip plane; polygon mode LINE (no edges along
// the near plane); flat shading; line loop and strip; 3-pixel points; and
// LINE mode with the user plane (edges along it drawn, as Mesa draws them);
// stippled line loop and strip (glLineStipple(2, 0x33F1)); 3-pixel-wide flat
// lines. All nine match llvmpipe's coverage exactly.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

constexpr int kWidth = 96, kHeight = 80;
constexpr float kProjection[16] = {1.2f, 0, 0,        0,  0, 1.5f, 0,         0,
                                   0.1f, 0, -1.0202f, -1, 0, 0,    -0.20202f, 0};
constexpr float kModelview[16] = {0.9f, 0.3f,  0, 0, -0.3f, 0.9f,  0.1f,  0,
                                  0,    -0.1f, 1, 0, 0.1f,  -0.2f, -2.0f, 1};
constexpr Vec4 kObjectPlane{0.5f, 1.0f, 0.0f, 0.3f};  // glClipPlane under kModelview

struct ColoredVertex {
  float x, y, z, r, g, b;
};
constexpr ColoredVertex kPolygon[] = {{-1, -1, 0.2f, 1, 0, 0},
                                      {1.2f, -0.8f, -0.5f, 0, 1, 0},
                                      {0.9f, 1, 1.9f, 0, 0, 1},
                                      {-0.8f, 0.9f, 1.0f, 1, 1, 0},
                                      {-1.1f, 0.2f, 0.5f, 0, 1, 1}};
constexpr ColoredVertex kTriangles[] = {
    {-0.5f, -0.6f, -1, 1, 1, 1},    {0.7f, -0.2f, 0.5f, 0, 0, 1},
    {0.1f, 0.8f, -0.3f, 1, 0, 0},   {-1.5f, 0.1f, 0.3f, 0, 1, 0},
    {-0.3f, -1.4f, -0.2f, 1, 0, 1}, {0.2f, 0.3f, 1.5f, 0.5f, 0.5f, 0.5f}};

std::vector<VertexInput> inputs(std::span<const ColoredVertex> vertices) {
  std::vector<VertexInput> out;
  for (const ColoredVertex& v : vertices) {
    VertexInput in;
    in.position = {v.x, v.y, v.z, 1};
    in.color = {v.r, v.g, v.b, 1};
    out.push_back(in);
  }
  return out;
}

struct Expected {
  int lit;
  long sum_r, sum_g, sum_b;
};

TEST(LlvmpipeSceneTest, ScenesMatchMesa) {
  const Expected expected[] = {
      {5930, 753479, 507037, 698489},  {5383, 655032, 464925, 659855}, {347, 40267, 44368, 41646},
      {5930, 1408772, 104192, 104192}, {293, 31530, 35894, 32810},     {60, 7272, 8037, 9567},
      {310, 36174, 35430, 36000},      {169, 19870, 21066, 19043},     {829, 90325, 81910, 96445}};
  for (int scene = 0; scene < 9; ++scene) {
    testing::TestTarget target(kWidth, kHeight, 24);
    DrawState state;
    state.viewport = {0, 0, kWidth, kHeight, 0.0, 1.0};
    state.projection = Mat4::from_column_major(kProjection);
    state.modelview = Mat4::from_column_major(kModelview);
    state.depth_test_enabled = true;
    if (scene == 1 || scene == 6) {
      // glClipPlane stores p · M⁻¹ (eye space).
      const Mat4 inverse_modelview = inverse(state.modelview);
      for (int j = 0; j < 4; ++j)
        state.clip_planes[0][j] = dot(kObjectPlane, inverse_modelview.column(j));
      state.clip_plane_enabled = 1;
    }
    if (scene == 2 || scene == 6)
      state.polygon_mode_front = state.polygon_mode_back = PolygonMode::kLine;
    if (scene == 3) state.shade_model = ShadeModel::kFlat;
    if (scene == 5) state.point_size = 3;
    if (scene == 7) state.line_stipple = {true, 2, 0x33F1};
    if (scene == 8) {
      state.line_width = 3;
      state.shade_model = ShadeModel::kFlat;
    }
    const bool lines = scene == 4 || scene >= 7;
    const Primitive first = lines        ? Primitive::kLineLoop
                            : scene == 5 ? Primitive::kPoints
                                         : Primitive::kPolygon;
    const Primitive second = lines        ? Primitive::kLineStrip
                             : scene == 5 ? Primitive::kPoints
                                          : Primitive::kTriangles;
    Pipeline pipeline(2);
    pipeline.draw(state, first, inputs(kPolygon), target.framebuffer);
    pipeline.draw(state, second, inputs(kTriangles), target.framebuffer);
    pipeline.finish();
    int lit = 0;
    long sums[3] = {0, 0, 0};
    for (size_t i = 0; i < target.memory.size(); i += 4) {
      lit += (target.memory[i] | target.memory[i + 1] | target.memory[i + 2]) != 0;
      for (size_t k = 0; k < 3; ++k) sums[k] += target.memory[i + k];
    }
    const Expected& e = expected[scene];
    EXPECT_EQ(lit, e.lit) << "scene " << scene;
    EXPECT_LE(std::labs(sums[0] - e.sum_r), 4) << "scene " << scene;
    EXPECT_LE(std::labs(sums[1] - e.sum_g), 4) << "scene " << scene;
    EXPECT_LE(std::labs(sums[2] - e.sum_b), 4) << "scene " << scene;
  }
}

}  // namespace
}  // namespace candela::pipeline
