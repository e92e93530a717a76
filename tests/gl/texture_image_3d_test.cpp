// 3D texture images through the C API, checked in the context (white-box):
// border texels kept (Gallium's Mesa strips them, so the conformance
// programs leave them out), the 2 × 2 × 2 halving of GL_GENERATE_MIPMAP and
// GLU, completeness of a 3D chain (the depth halves too, §3.8.10), the
// unit a draw gets, and robustness (huge sizes and offsets).
#include "gl/texture_image_3d.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "gl/texture_draw_state.hpp"
#include "gl/texture_objects.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using TextureImage3dTest = testing::GlTest;

uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return r | g << 8 | b << 16 | a << 24;
}

const TextureObject& bound_3d(const Context& c) {
  return bound_texture(c, 0, TextureBindingTarget::k3d);
}

void load_volume(int w, int h, int d, GLint level = 0, GLint border = 0) {
  std::vector<uint8_t> texels(static_cast<size_t>(w * h * d * 4));
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<uint8_t>(i * 7);
  glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA, w, h, d, border, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.data());
}

TEST_F(TextureImage3dTest, BorderTexelsAreKept) {
  load_volume(4, 6, 4, 0, 1);
  ASSERT_EQ(take_error(), GLenum{GL_NO_ERROR});
  const pipeline::TextureLevel& level = bound_3d(context).image->levels[0];
  EXPECT_EQ(level.width, 2);
  EXPECT_EQ(level.height, 4);
  EXPECT_EQ(level.depth, 2);
  EXPECT_EQ(level.border, 1);
  EXPECT_EQ(level.texels.size(), 4u * 6u * 4u);
  EXPECT_EQ(level.texels[1], rgba(28, 35, 42, 49));  // client texel 1, border included
  EXPECT_EQ(bound_3d(context).image->target, pipeline::TextureTarget::k3d);
  GLint depth = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &depth);
  EXPECT_EQ(depth, 4);
  // A border of 1 needs at least 2 texels on each axis.
  load_volume(4, 4, 1, 0, 1);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
}

TEST_F(TextureImage3dTest, HalvingAveragesEightTexels) {
  pipeline::TextureLevel level;
  level.width = 2, level.height = 2, level.depth = 2;
  for (uint32_t i = 0; i < 8; ++i) level.texels.push_back(rgba(i, 10 * i, 255, 3 * (i & 1)));
  const pipeline::TextureLevel rounded = halve_volume_level(level);
  ASSERT_EQ(rounded.texels.size(), 1u);
  EXPECT_EQ(rounded.depth, 1);
  // Sums 28, 280, 2040, 12: means 3.5, 35, 255, 1.5.
  EXPECT_EQ(rounded.texels[0], rgba(4, 35, 255, 2));
  EXPECT_EQ(halve_volume_level(level, /*round=*/false).texels[0], rgba(3, 35, 255, 1));
  // An axis of 1 stays 1 and averages only the others: 4 × 1 × 2 → 2 × 1 × 1.
  pipeline::TextureLevel flat;
  flat.width = 4, flat.height = 1, flat.depth = 2;
  for (uint32_t i = 0; i < 8; ++i) flat.texels.push_back(rgba(8 * i, 0, 0, 0));
  const pipeline::TextureLevel half = halve_volume_level(flat);
  ASSERT_EQ(half.texels.size(), 2u);
  EXPECT_EQ(half.texels[0], rgba((0 + 8 + 32 + 40 + 2) / 4, 0, 0, 0));
}

TEST_F(TextureImage3dTest, ChainIsCompleteOnlyWhenTheDepthHalves) {
  glEnable(GL_TEXTURE_3D);
  load_volume(4, 4, 8, 0);
  load_volume(2, 2, 4, 1);
  load_volume(1, 1, 2, 2);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  EXPECT_FALSE(make_texture_unit(context, 0).enabled());  // level 3 (1 × 1 × 1) missing
  load_volume(1, 1, 1, 3);
  EXPECT_TRUE(make_texture_unit(context, 0).enabled());
  load_volume(1, 1, 1, 2);  // the depth of level 2 should be 2
  EXPECT_FALSE(make_texture_unit(context, 0).enabled());
  glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  load_volume(4, 4, 8, 0);  // regenerates levels 1 … 3
  const pipeline::TextureUnit unit = make_texture_unit(context, 0);
  ASSERT_TRUE(unit.enabled());
  EXPECT_EQ(unit.image->levels[3].depth, 1);
  EXPECT_EQ(unit.image->levels[2].depth, 2);
  EXPECT_EQ(unit.sampler.wrap_r, pipeline::TextureWrap::kClampToEdge);
  EXPECT_EQ(unit.sampler.max_level, 3);
}

TEST_F(TextureImage3dTest, HugeSizesAndOffsetsAreErrors) {
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(take_error(), GLenum{GL_OUT_OF_MEMORY});
  load_volume(2, 2, 2);
  std::vector<uint8_t> texel(4, 0);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0x7FFFFFFF, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                  texel.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 1, 1, 1, 0x7FFFFFFF, GL_RGBA, GL_UNSIGNED_BYTE,
                  texel.data());
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0x7FFFFFFF);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0x7FFFFFFF);
  load_volume(2, 2, 2);
  EXPECT_EQ(take_error(), GLenum{GL_OUT_OF_MEMORY});
}

// The default textures (name 0) have their targets from the start, so
// their images are sampled as 1D, 3D and cube maps, not as 2D ones.
TEST_F(TextureImage3dTest, DefaultObjectsSampleAsTheirTarget) {
  load_volume(2, 2, 2);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_3D);
  pipeline::TextureUnit unit = make_texture_unit(context, 0);
  ASSERT_TRUE(unit.enabled());
  EXPECT_EQ(unit.image->target, pipeline::TextureTarget::k3d);
  glDisable(GL_TEXTURE_3D);
  const uint8_t texel[4] = {1, 2, 3, 4};
  for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; ++face)
    glTexImage2D(face, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  unit = make_texture_unit(context, 0);
  ASSERT_TRUE(unit.enabled());
  EXPECT_EQ(unit.image->target, pipeline::TextureTarget::kCubeMap);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  unit = make_texture_unit(context, 0);
  ASSERT_TRUE(unit.enabled());
  EXPECT_EQ(unit.image->target, pipeline::TextureTarget::k1d);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

}  // namespace
}  // namespace candela::gl
