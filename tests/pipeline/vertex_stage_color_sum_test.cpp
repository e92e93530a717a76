// pipeline/vertex_stage.cpp with GL_COLOR_SUM and lighting off (GL 1.4
// §3.9): the secondary colour, clamped, is added to the colour, or kept in
// its own varyings when a texture comes between.
#include <gtest/gtest.h>

#include <memory>

#include "pipeline/vertex_stage.hpp"
#include "pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

VertexInput vertex_with(Vec4 color, Vec3 secondary) {
  VertexInput v;
  v.color = color;
  v.secondary_color = secondary;
  return v;
}

float varying(const ClipSpaceVertex& v, int index) {
  return v.varyings[static_cast<size_t>(index)];
}

TEST(VertexStageColorSum, OffLeavesTheColourAlone) {
  DrawState state;
  const ClipSpaceVertex out = transform_vertex(
      make_vertex_transform(state), vertex_with({0.2f, 0.3f, 0.4f, 0.5f}, {0.5f, 0.5f, 0.5f}));
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor), 0.2f);
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor + 2), 0.4f);
  EXPECT_EQ(varying(out, kVaryingSecondary), 0.0f);
}

TEST(VertexStageColorSum, UntexturedSumsClampedColours) {
  DrawState state;
  state.color_sum = true;
  const ClipSpaceVertex out = transform_vertex(
      make_vertex_transform(state), vertex_with({0.2f, 1.5f, 0.4f, 0.5f}, {0.5f, 0.25f, -3.0f}));
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor), 0.7f);
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor + 1), 1.25f);  // 1 + 0.25: the sum clamps later
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor + 2), 0.4f);   // a negative secondary adds 0
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor + 3), 0.5f);   // alpha is the primary's
}

TEST(VertexStageColorSum, TexturedKeepsTheSecondaryColourApart) {
  DrawState state;
  state.color_sum = true;
  state.textures[0].image = std::make_shared<TextureImage>();
  ASSERT_TRUE(colour_sum_after_texturing(state));
  const ClipSpaceVertex out = transform_vertex(
      make_vertex_transform(state), vertex_with({0.2f, 0.3f, 0.4f, 1}, {0.5f, 2.0f, 0.1f}));
  EXPECT_FLOAT_EQ(varying(out, kVaryingColor), 0.2f);
  EXPECT_FLOAT_EQ(varying(out, kVaryingSecondary), 0.5f);
  EXPECT_FLOAT_EQ(varying(out, kVaryingSecondary + 1), 1.0f);
  EXPECT_FLOAT_EQ(varying(out, kVaryingSecondary + 2), 0.1f);
}

// With lighting on, the secondary colour is the lit one (§3.9): the
// vertex's glSecondaryColor is not used and GL_COLOR_SUM alone adds nothing.
TEST(VertexStageColorSum, LightingIgnoresTheVertexSecondaryColour) {
  DrawState state;
  state.color_sum = true;
  state.lighting.enabled = true;
  state.textures[0].image = std::make_shared<TextureImage>();
  EXPECT_FALSE(colour_sum_after_texturing(state));  // GL_SINGLE_COLOR
  const ClipSpaceVertex out =
      transform_vertex(make_vertex_transform(state), vertex_with({1, 1, 1, 1}, {0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(varying(out, kVaryingSecondary), 0.0f);
}

// §3.9 clamps the sum to [0, 1] before fog (§3.10). Mesa 22.3 does not
// (it fogs the unclamped sum), so tests/conformance keeps its sums in range.
TEST(VertexStageColorSum, TheSumIsClampedBeforeFog) {
  testing::TestTarget target(4, 4);
  DrawState state = testing::window_state(4, 4);
  state.color_sum = true;
  state.fog = {true, FogMode::kLinear, 1.0f, 0.0f, 1.0f, {0, 0, 0, 1}, true};
  std::vector<VertexInput> quad{testing::vertex(0, 0), testing::vertex(4, 0), testing::vertex(4, 4),
                                testing::vertex(0, 4)};
  for (VertexInput& v : quad) {
    v.color = {0.8f, 0.3f, 0, 1};
    v.secondary_color = {0.8f, 0.3f, 0};
    v.fog_coord = 0.5f;  // f = 0.5 towards black
  }
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kQuads, quad, target);
  EXPECT_NEAR(target.color(2, 2).x, 0.5f, 1.0f / 255);  // min(1.6, 1) · 0.5, not 0.8
  EXPECT_NEAR(target.color(2, 2).y, 0.3f, 1.0f / 255);  // 0.6 · 0.5
}

}  // namespace
}  // namespace candela::pipeline
