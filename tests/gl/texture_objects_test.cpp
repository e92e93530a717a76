// Texture objects, images and completeness through the C API, checked in
// the context (white-box): naming and binding, deletion unbinding every
// unit, copy-on-write of images a draw holds, level storage with borders
// and formats, completeness (§3.8.10), GL_GENERATE_MIPMAP, and errors and
// robustness (huge sizes, NaN parameters, calls inside glBegin).
#include "gl/texture_objects.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gl/draw_state_builder.hpp"
#include "gl_fixture.hpp"

namespace candela::gl {
namespace {

using TextureObjectsTest = testing::GlTest;

uint32_t rgba(uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return r | g << 8 | b << 16 | a << 24;
}

const TextureObject& bound_2d(const Context& c, int unit = 0) {
  return bound_texture(c, unit, TextureBindingTarget::k2d);
}

void load_rgba(int width, int height, uint8_t seed = 0, GLint level = 0) {
  std::vector<uint8_t> texels(static_cast<size_t>(width * height * 4));
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<uint8_t>(i * 13 + seed);
  glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.data());
}

TEST_F(TextureObjectsTest, NamesBindAndDelete) {
  GLuint names[3] = {};
  glGenTextures(3, names);
  EXPECT_EQ(names[0], 1u);
  EXPECT_EQ(names[2], 3u);
  EXPECT_FALSE(glIsTexture(names[0]));  // reserved, not yet a texture
  glBindTexture(GL_TEXTURE_2D, names[0]);
  EXPECT_TRUE(glIsTexture(names[0]));
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glBindTexture(GL_TEXTURE_1D, names[0]);  // another target: an error, no change
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});
  glDeleteTextures(1, names);
  EXPECT_FALSE(glIsTexture(names[0]));
  for (const TextureUnitState& unit : context.state.texture.unit_state)
    EXPECT_EQ(unit.bindings[1], 0u);  // unbound from units 0 and 2
  glBindTexture(GL_TEXTURE_2D, 100);  // a name never generated becomes a texture
  EXPECT_TRUE(glIsTexture(100));
  GLuint next = 0;
  glGenTextures(1, &next);
  EXPECT_EQ(next, 101u);  // Mesa continues above the highest name used
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

TEST_F(TextureObjectsTest, DefaultTextureIsSharedByUnits) {
  load_rgba(2, 2);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(&bound_2d(context, 1), &bound_2d(context, 0));
  EXPECT_EQ(bound_2d(context, 1).image->levels[0].width, 2);
}

TEST_F(TextureObjectsTest, LevelsStoreBaseFormatsExpanded) {
  const uint8_t la[4] = {10, 200, 30, 40};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 2, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE,
               la);
  const pipeline::TextureImage& image = *bound_2d(context).image;
  EXPECT_EQ(image.format, pipeline::TextureBaseFormat::kLuminanceAlpha);
  EXPECT_EQ(image.levels[0].texels,
            (std::vector<uint32_t>{rgba(10, 10, 10, 200), rgba(30, 30, 30, 40)}));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 2, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
  EXPECT_EQ(bound_2d(context).image->levels[0].texels,
            (std::vector<uint32_t>{rgba(10, 10, 10, 10), rgba(30, 30, 30, 30)}));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 2, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
  EXPECT_EQ(bound_2d(context).image->levels[0].texels,
            (std::vector<uint32_t>{rgba(0, 0, 0, 200), rgba(0, 0, 0, 40)}));
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
}

TEST_F(TextureObjectsTest, BorderTexelsAreKept) {
  // A 2 x 2 image with a border: 4 x 4 stored texels, reported width 4.
  std::vector<uint8_t> texels(4 * 4 * 4);
  for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<uint8_t>(i);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  const pipeline::TextureLevel& level = bound_2d(context).image->levels[0];
  EXPECT_EQ(level.width, 2);
  EXPECT_EQ(level.height, 2);
  EXPECT_EQ(level.border, 1);
  ASSERT_EQ(level.texels.size(), 16u);
  EXPECT_EQ(level.texels[5], rgba(20, 21, 22, 23));  // interior texel (0, 0)
  GLint width = 0, border = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &border);
  EXPECT_EQ(width, 4);
  EXPECT_EQ(border, 1);
  // Sub-images address the border at offset -1.
  const uint8_t white[8] = {255, 255, 255, 255, 255, 255, 255, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  EXPECT_EQ(bound_2d(context).image->levels[0].texels[0], 0xFFFFFFFFu);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  EXPECT_EQ(bound_2d(context).image->levels[0].texels[15], 0xFFFFFFFFu);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
}

TEST_F(TextureObjectsTest, ImagesHeldByADrawAreCopiedOnWrite) {
  glEnable(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  load_rgba(4, 4);
  const pipeline::DrawState held = make_draw_state(context);
  ASSERT_TRUE(held.textures[0].enabled());
  const std::vector<uint32_t> before = held.textures[0].image->levels[0].texels;
  const uint8_t white[4] = {255, 255, 255, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  EXPECT_EQ(held.textures[0].image->levels[0].texels, before);  // the draw's copy is intact
  EXPECT_NE(held.textures[0].image.get(), bound_2d(context).image.get());
  EXPECT_EQ(bound_2d(context).image->levels[0].texels[0], 0xFFFFFFFFu);
  // Without a holder, the image is changed in place.
  const pipeline::TextureImage* current = bound_2d(context).image.get();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
  EXPECT_EQ(bound_2d(context).image.get(), current);
}

TEST_F(TextureObjectsTest, CompletenessFollowsTheMinFilterAndLevels) {
  glEnable(GL_TEXTURE_2D);
  load_rgba(4, 2);
  // The initial min filter needs mipmaps: incomplete with one level.
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
  load_rgba(2, 1, 0, 1);
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
  load_rgba(1, 1, 0, 2);
  pipeline::DrawState d = make_draw_state(context);
  ASSERT_TRUE(d.textures[0].enabled());
  EXPECT_EQ(d.textures[0].sampler.max_level, 2);
  load_rgba(2, 2, 0, 1);  // a level of the wrong size breaks the chain
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);  // … unless beyond max level
  EXPECT_TRUE(make_draw_state(context).textures[0].enabled());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  EXPECT_TRUE(make_draw_state(context).textures[0].enabled());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 5);  // a base level never specified
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);  // base > max
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
}

TEST_F(TextureObjectsTest, TargetPriorityAndUnsupportedTargets) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  load_rgba(2, 2);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);  // 2D wins over 1D, whose texture is incomplete
  EXPECT_TRUE(make_draw_state(context).textures[0].enabled());
  glEnable(GL_TEXTURE_3D);  // 3D wins and Candela cannot sample it: the unit is off
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
}

TEST_F(TextureObjectsTest, DrawStateCarriesSamplerEnvTexgenAndMatrix) {
  glActiveTexture(GL_TEXTURE1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 10);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 10);  // sum clamped to 16
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glScalef(2, 2, 2);
  load_rgba(2, 2);
  glEnable(GL_TEXTURE_2D);
  const pipeline::TextureUnit unit = make_draw_state(context).textures[1];
  ASSERT_TRUE(unit.enabled());
  EXPECT_FALSE(make_draw_state(context).textures[0].enabled());
  EXPECT_EQ(unit.sampler.min_filter, pipeline::TextureFilter::kLinear);
  EXPECT_EQ(unit.sampler.wrap_s, pipeline::TextureWrap::kMirroredRepeat);
  EXPECT_EQ(unit.sampler.lod_bias, 16.0f);
  EXPECT_EQ(unit.env_mode, pipeline::TextureEnvMode::kCombine);
  EXPECT_EQ(unit.combine.rgb_arguments[1].source, pipeline::CombineSource::kTextureUnit);
  EXPECT_EQ(unit.combine.rgb_arguments[1].unit, 0);
  EXPECT_EQ(unit.combine.rgb_arguments[1].operand, pipeline::CombineOperand::kOneMinusSrcAlpha);
  EXPECT_TRUE(unit.texgen[1].enabled);
  EXPECT_FALSE(unit.texgen[0].enabled);
  EXPECT_EQ(unit.texgen[1].mode, pipeline::TexGenMode::kSphereMap);
  EXPECT_FALSE(unit.matrix_is_identity);
  EXPECT_EQ(unit.matrix(0, 0), 2.0f);
  // Window-space draws (glBitmap, glDrawPixels) take the raster position's
  // coordinates as they are.
  const pipeline::TextureUnit window = make_window_space_draw_state(context).textures[1];
  EXPECT_TRUE(window.matrix_is_identity);
  EXPECT_FALSE(window.texgen[1].enabled);
}

TEST_F(TextureObjectsTest, GenerateMipmapBuildsTheChain) {
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  const uint8_t texels[4 * 4] = {0,  0,  0,  0,  100, 100, 100, 100,
                                 10, 20, 30, 40, 255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  const pipeline::TextureImage& image = *bound_2d(context).image;
  ASSERT_EQ(image.levels.size(), 2u);
  EXPECT_EQ(image.levels[1].width, 1);
  // (0 + 100 + 10 + 255 + 2) / 4 = 91, … per component.
  EXPECT_EQ(image.levels[1].texels[0], rgba(91, 94, 96, 99));
  glEnable(GL_TEXTURE_2D);
  EXPECT_TRUE(make_draw_state(context).textures[0].enabled());
}

TEST_F(TextureObjectsTest, CopyTexImageReadsTheFramebuffer) {
  std::vector<uint8_t> pixels(8 * 8 * 4, 0);
  context.framebuffer.color = {pixels.data(), 8, 8, 0, true, pipeline::ColorFormat::kRgba8};
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>(i);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 6, 7, 4, 2, 0);  // partly outside
  ASSERT_EQ(take_error(), GLenum{GL_NO_ERROR});
  const pipeline::TextureLevel& level = bound_2d(context).image->levels[0];
  ASSERT_EQ(level.texels.size(), 8u);
  const size_t p = (7 * 8 + 6) * 4;  // window (6, 7)
  EXPECT_EQ(level.texels[0], rgba(pixels[p], pixels[p + 1], pixels[p + 2], 255));
  EXPECT_EQ(level.texels[2], rgba(0, 0, 0, 255));  // x = 8: outside, read as 0; RGB: alpha 1
}

TEST_F(TextureObjectsTest, ErrorsAndRobustness) {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 14, 1 << 14, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(take_error(), GLenum{GL_OUT_OF_MEMORY});  // 2^28 texels: refused, no crash
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, (1 << 14) + 3, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});  // narrower than its border
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});  // not a power of two: accepted, zeros
  EXPECT_EQ(bound_2d(context).image->levels[0].texels, std::vector<uint32_t>(15, 0u));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float huge = 1e30f;
  for (GLenum pname : {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_WRAP_S}) {
    glTexParameterf(GL_TEXTURE_2D, pname, nan);
    EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
    glTexParameterf(GL_TEXTURE_2D, pname, huge);
    EXPECT_EQ(take_error(), GLenum{GL_INVALID_ENUM});
  }
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, nan);
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_VALUE});
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, huge);  // saturates: a valid level
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, nan);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, nan);
  const GLfloat nan_plane[4] = {nan, huge, -huge, 0};
  glTexGenfv(GL_S, GL_EYE_PLANE, nan_plane);
  EXPECT_EQ(take_error(), GLenum{GL_NO_ERROR});
  glEnable(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  EXPECT_EQ(make_draw_state(context).textures[0].sampler.lod_bias, 0.0f);  // NaN bias: none
  glBegin(GL_TRIANGLES);
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glEnd();
  EXPECT_EQ(take_error(), GLenum{GL_INVALID_OPERATION});
}

}  // namespace
}  // namespace candela::gl
