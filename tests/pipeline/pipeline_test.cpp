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
