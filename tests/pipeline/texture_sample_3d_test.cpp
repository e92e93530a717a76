// 3D texture sampling (texture_sample.hpp, OpenGL 1.5 spec §3.8.7–3.8.8):
// NEAREST against ⌊u⌋, ⌊v⌋, ⌊w⌋, LINEAR against a brute-force trilinear
// reference (equation 3.21 with γ), GL_TEXTURE_WRAP_R on its own, λ from
// the 3D scale factor, and mipmap levels of a volume.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/texture_sample.hpp"

namespace candela::pipeline {
namespace {

uint32_t pack(int r, int g, int b, int a) {
  return static_cast<uint32_t>(r) | static_cast<uint32_t>(g) << 8 | static_cast<uint32_t>(b) << 16 |
         static_cast<uint32_t>(a) << 24;
}

// A w × h × d level whose texel (i, j, k) has red 20·i, green 20·j, blue 20·k.
TextureLevel ramp_volume(int w, int h, int d) {
  TextureLevel level;
  level.width = w, level.height = h, level.depth = d;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) level.texels.push_back(pack(20 * i, 20 * j, 20 * k, 255));
  return level;
}

TextureImage volume_image(int w, int h, int d) {
  TextureImage image;
  image.target = TextureTarget::k3d;
  image.levels.push_back(ramp_volume(w, h, d));
  return image;
}

TextureSampler sampler(TextureFilter filter, TextureWrap wrap) {
  TextureSampler s;
  s.min_filter = s.mag_filter = filter;
  s.wrap_s = s.wrap_t = s.wrap_r = wrap;
  return s;
}

TEST(TextureSample3d, NearestPicksTheTexelOfEachAxis) {
  const TextureImage image = volume_image(4, 3, 5);
  const TextureSampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  const Vec4 texel = sample_texture(image, s, 0.6f, 0.5f, -1.0f, 0.75f);  // (2, 1, 3)
  EXPECT_FLOAT_EQ(texel.x, 40.0f / 255.0f);
  EXPECT_FLOAT_EQ(texel.y, 20.0f / 255.0f);
  EXPECT_FLOAT_EQ(texel.z, 60.0f / 255.0f);
  // REPEAT on r: r = 1.1 is image 0 again (⌊5.5⌋ mod 5).
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.6f, 0.5f, -1.0f, 1.1f).z, 0.0f);
}

// The 8 texels around (u − ½, v − ½, w − ½) under CLAMP_TO_EDGE, weights
// quantised to 1/256 as the sampler quantises them.
Vec4 trilinear_reference(const TextureLevel& level, float s, float t, float r) {
  auto axis = [](float coordinate, int n, int& i0, int& i1, float& weight) {
    const float u = std::clamp(coordinate * static_cast<float>(n), 0.5f, n - 0.5f) - 0.5f;
    const float fixed = std::floor(u * 256.0f);
    i0 = static_cast<int>(std::floor(fixed / 256.0f));
    i1 = std::min(i0 + 1, n - 1);
    weight = (fixed - static_cast<float>(i0) * 256.0f) / 256.0f;
  };
  int i[2], j[2], k[2];
  float alpha = 0, beta = 0, gamma = 0;
  axis(s, level.width, i[0], i[1], alpha);
  axis(t, level.height, j[0], j[1], beta);
  axis(r, level.depth, k[0], k[1], gamma);
  Vec4 sum{0, 0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, g = c >> 2;
    const float weight = (a ? alpha : 1 - alpha) * (b ? beta : 1 - beta) * (g ? gamma : 1 - gamma);
    const uint32_t texel =
        level.texels[(static_cast<size_t>(k[g]) * level.height + j[b]) * level.width + i[a]];
    sum = sum + Vec4{float(texel & 0xFF), float((texel >> 8) & 0xFF), float((texel >> 16) & 0xFF),
                     float(texel >> 24)} *
                    weight;
  }
  return sum * (1.0f / 255.0f);
}

TEST(TextureSample3d, LinearMatchesATrilinearReference) {
  const TextureImage image = volume_image(5, 4, 6);
  const TextureSampler s = sampler(TextureFilter::kLinear, TextureWrap::kClampToEdge);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> coordinate(-0.2f, 1.2f);
  for (int n = 0; n < 500; ++n) {
    const float x = coordinate(random), y = coordinate(random), z = coordinate(random);
    const Vec4 expected = trilinear_reference(image.levels[0], x, y, z);
    const Vec4 got = sample_texture(image, s, x, y, -1.0f, z);
    EXPECT_NEAR(got.x, expected.x, 1e-4f) << x << " " << y << " " << z;
    EXPECT_NEAR(got.y, expected.y, 1e-4f);
    EXPECT_NEAR(got.z, expected.z, 1e-4f);
  }
}

TEST(TextureSample3d, WrapRAloneDecidesTheImage) {
  const TextureImage image = volume_image(2, 2, 4);
  TextureSampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  s.wrap_r = TextureWrap::kClampToBorder;
  s.border_color = {1, 0, 1, 1};
  const Vec4 outside = sample_texture(image, s, 0.25f, 0.25f, -1.0f, 1.2f);
  EXPECT_FLOAT_EQ(outside.x, 1.0f);  // the border colour
  EXPECT_FLOAT_EQ(outside.y, 0.0f);
  s.wrap_r = TextureWrap::kMirroredRepeat;  // r = 1.2 mirrors to 0.8: image 3
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.25f, 0.25f, -1.0f, 1.2f).z, 60.0f / 255.0f);
  s.wrap_r = TextureWrap::kClampToEdge;
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.25f, 0.25f, -1.0f, -3.0f).z, 0.0f);
}

TEST(TextureSample3d, LodTakesTheDepthTerm) {
  const TextureImage image = volume_image(8, 8, 32);
  const TextureSampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  // ∂w/∂x = 32 · 1/8 = 4 texels per pixel: λ = 2.
  EXPECT_NEAR(texture_lod(image, s, 0, 0, 0, 0, 1.0f / 8, 0), 2.0f, 1e-6f);
  // With ∂u/∂x = 1 too, ρ² = 1 + 16 (the terms add, equation 3.17): λ =
  // ½ log2 17 in the sampler's piecewise-linear log2, 4 + 1/16.
  EXPECT_NEAR(texture_lod(image, s, 1.0f / 8, 0, 0, 0, 1.0f / 8, 0), 0.5f * (4.0f + 1.0f / 16),
              1e-6f);
  // ∂r/∂y counts in the y term, of which the larger is taken.
  EXPECT_NEAR(texture_lod(image, s, 1.0f / 8, 0, 0, 0, 0, 1.0f / 4), 3.0f, 1e-6f);
  // A 2D image ignores r.
  TextureImage flat = image;
  flat.target = TextureTarget::k2d;
  EXPECT_NEAR(texture_lod(flat, s, 1.0f / 8, 0, 0, 0, 1.0f / 8, 0), 0.0f, 1e-5f);
}

TEST(TextureSample3d, MipmapNearestSelectsTheVolumeLevel) {
  TextureImage image = volume_image(4, 4, 4);
  TextureLevel level1 = ramp_volume(2, 2, 2);
  for (uint32_t& texel : level1.texels) texel = pack(7, 8, 9, 255);
  image.levels.push_back(level1);
  TextureSampler s = sampler(TextureFilter::kNearestMipmapNearest, TextureWrap::kRepeat);
  s.mag_filter = TextureFilter::kNearest;
  s.max_level = 1;
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.1f, 0.1f, 1.2f, 0.9f).x, 7.0f / 255.0f);
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.1f, 0.1f, 0.2f, 0.9f).z, 60.0f / 255.0f);
}

// §3.8.9: with a LINEAR magnification filter and a NEAREST_MIPMAP_*
// minification one, λ ≤ c = 0.5 still magnifies, for 3D textures as for
// 2D (llvmpipe minifies 3D textures from λ > 0: texture_3d_mipmap.c).
TEST(TextureSample3d, MagnificationThresholdIsAHalfForNearestMipmaps) {
  TextureImage image = volume_image(4, 4, 4);
  TextureLevel level1 = ramp_volume(2, 2, 2);
  for (uint32_t& texel : level1.texels) texel = pack(255, 255, 255, 255);
  image.levels.push_back(level1);
  TextureLevel level2 = ramp_volume(1, 1, 1);
  image.levels.push_back(level2);
  TextureSampler s = sampler(TextureFilter::kNearestMipmapLinear, TextureWrap::kClampToEdge);
  s.mag_filter = TextureFilter::kLinear;
  s.max_level = 2;
  // λ = 0.4: magnified, LINEAR on level 0 between texels 1 and 2 of s.
  EXPECT_NEAR(sample_texture(image, s, 0.5f, 0.125f, 0.4f, 0.125f).x, 30.0f / 255.0f, 1e-6f);
  // λ = 0.75: minified, NEAREST on levels 0 and 1 blended 1 : 3.
  EXPECT_NEAR(sample_texture(image, s, 0.5f, 0.125f, 0.75f, 0.125f).x,
              (0.25f * 40.0f + 0.75f * 255.0f) / 255.0f, 1e-6f);
}

}  // namespace
}  // namespace candela::pipeline
