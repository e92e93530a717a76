#include "pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <random>

#include "pipeline/pipeline_test_util.hpp"
#include "raster/triangle_setup.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

// The raster reference: setup_triangle + covers_pixel on the window positions.
int coverage_mismatches(const TestTarget& target, const std::vector<VertexInput>& v, int width,
                        int height) {
  const auto setup = raster::setup_triangle(
      {v[0].position.x, v[0].position.y}, {v[1].position.x, v[1].position.y},
      {v[2].position.x, v[2].position.y}, raster::pixel_rect_of_size(width, height));
  int mismatches = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      mismatches += target.lit(x, y) != (setup && setup->covers_pixel(x, y));
  return mismatches;
}

// Coverage equals the raster reference exactly for random triangles of both
// windings inside the viewport, on a 1/16-pixel lattice (so the transform to
// window coordinates is exact), many crossing tiles.
TEST(PipelineTest, TriangleCoverageMatchesRasterReference) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 256 * 16);
  Pipeline pipeline(1);
  for (int trial = 0; trial < 200; ++trial) {
    TestTarget target(256, 256);
    const DrawState state = window_state(256, 256);
    std::vector<VertexInput> v;
    for (int i = 0; i < 3; ++i)
      v.push_back(
          vertex(static_cast<float>(coord(rng)) / 16.0f, static_cast<float>(coord(rng)) / 16.0f));
    testing::draw(pipeline, state, Primitive::kTriangles, v, target);
    EXPECT_EQ(coverage_mismatches(target, v, 256, 256), 0) << "trial " << trial;
  }
}

// Triangles reaching outside the viewport are clipped; the clipped polygon
// covers the same pixels up to the rounding of the new vertices (a few
// pixels on the edges of large triangles).
TEST(PipelineTest, ClippedTriangleCoverageNearReference) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> coord(-60.0f, 190.0f);
  Pipeline pipeline(1);
  for (int trial = 0; trial < 100; ++trial) {
    TestTarget target(130, 100);
    const DrawState state = window_state(130, 100);
    std::vector<VertexInput> v;
    for (int i = 0; i < 3; ++i) v.push_back(vertex(coord(rng), coord(rng) * 0.7f));
    testing::draw(pipeline, state, Primitive::kTriangles, v, target);
    EXPECT_LE(coverage_mismatches(target, v, 130, 100), 3) << "trial " << trial;
  }
}

}  // namespace
}  // namespace candela::pipeline

namespace candela::pipeline {
namespace {

// A random scene: many draws of every primitive type with random state
// (depth functions, shading, culling, polygon modes, scissor), drawn into
// 24-bit depth and RGBA8.
void draw_random_scene(Pipeline& pipeline, TestTarget& target, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coord(-30.0f, 230.0f), depth(-1.0f, 1.0f), unit(0.0f, 1.0f);
  ClearRequest clear;
  clear.color = clear.depth = true;
  clear.color_value = {0.1f, 0.2f, 0.3f, 1.0f};
  clear.rect = target.framebuffer.bounds();
  pipeline.clear(clear, target.framebuffer);
  for (int draw = 0; draw < 120; ++draw) {
    DrawState state = window_state(200, 150);
    state.depth_test_enabled = rng() % 4 != 0;
    state.depth_func = raster::kDepthFuncs[rng() % 8].func;
    state.shade_model = rng() % 2 ? ShadeModel::kFlat : ShadeModel::kSmooth;
    state.cull.enabled = rng() % 3 == 0;
    state.polygon_mode_back = static_cast<PolygonMode>(rng() % 3);
    state.line_width = static_cast<float>(1 + rng() % 3);
    state.point_size = static_cast<float>(1 + rng() % 4);
    if (rng() % 5 == 0) {
      state.scissor_enabled = true;
      state.scissor = {static_cast<int>(rng() % 100), static_cast<int>(rng() % 70), 150, 120};
    }
    const auto primitive = static_cast<Primitive>(rng() % 10);
    std::vector<VertexInput> v(3 + rng() % 12);
    for (VertexInput& in : v)
      in = vertex(coord(rng), coord(rng) * 0.75f, depth(rng), {unit(rng), unit(rng), unit(rng), 1});
    pipeline.draw(state, primitive, v, target.framebuffer);
  }
  pipeline.finish();
}

TEST(PipelineTest, OutputIndependentOfThreadsAndBatching) {
  TestTarget reference(200, 150, 24);
  Pipeline single(1);
  single.set_batching(false);
  draw_random_scene(single, reference, 11);
  int lit = 0;
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x) lit += reference.color(x, y) != Vec4{0.1f, 0.2f, 0.3f, 1.0f};
  EXPECT_GT(lit, 5000);  // the scene draws something
  for (int threads : {1, 2, 4})
    for (bool batching : {true, false}) {
      TestTarget target(200, 150, 24);
      Pipeline pipeline(threads);
      pipeline.set_batching(batching);
      draw_random_scene(pipeline, target, 11);
      EXPECT_EQ(target.memory, reference.memory) << threads << " threads, batching " << batching;
      EXPECT_EQ(target.framebuffer.depth.values, reference.framebuffer.depth.values);
    }
}

// A scene larger than one batch (the scene limit) still draws in order.
TEST(PipelineTest, ManyTrianglesFlushInOrder) {
  TestTarget target(64, 64, 16);
  Pipeline pipeline(2);
  DrawState state = window_state(64, 64);
  std::vector<VertexInput> v;
  for (int i = 0; i < 5000; ++i) {
    const Vec4 color = i == 4999 ? Vec4{0, 1, 0, 1} : Vec4{1, 0, 0, 1};
    v.push_back(vertex(0, 0, 0, color));
    v.push_back(vertex(4, 0, 0, color));
    v.push_back(vertex(0, 4, 0, color));
  }
  testing::draw(pipeline, state, Primitive::kTriangles, v, target);
  EXPECT_EQ(target.color(1, 1), (Vec4{0, 1, 0, 1}));
}

}  // namespace
}  // namespace candela::pipeline
