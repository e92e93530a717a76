// pipeline/vertex_stage.cpp with GL_COLOR_SUM and lighting off (GL 1.4
// §3.9): the secondary colour, clamped, is added to the colour, or kept in
// its own varyings when a texture comes between.
#include <gtest/gtest.h>

#include <memory>

#include "pipeline/vertex_stage.hpp"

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

}  // namespace
}  // namespace candela::pipeline
