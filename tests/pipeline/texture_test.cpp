// Texturing in the pipeline: the wrap modes and filters of
// texture_sample.hpp against the spec's equations, the texture functions of
// texture_env.hpp (tables 3.22–3.24), coordinate generation, and textured
// draws through Pipeline::draw (perspective-correct coordinates, units in
// order).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "core/transform.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"
#include "pipeline/texture_coordinates.hpp"
#include "pipeline/texture_env.hpp"
#include "pipeline/texture_sample.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;
using testing::vertex;
using testing::window_state;

uint32_t pack(int r, int g, int b, int a) {
  return static_cast<uint32_t>(r) | static_cast<uint32_t>(g) << 8 | static_cast<uint32_t>(b) << 16 |
         static_cast<uint32_t>(a) << 24;
}

// A w × h level whose texel (i, j) has red i·16, green j·16.
TextureLevel ramp_level(int w, int h) {
  TextureLevel level;
  level.width = w;
  level.height = h;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) level.texels.push_back(pack(i * 16, j * 16, 0, 255));
  return level;
}

TextureImage ramp_image(int w, int h) {
  TextureImage image;
  image.levels.push_back(ramp_level(w, h));
  return image;
}

TextureSampler sampler(TextureFilter filter, TextureWrap wrap) {
  TextureSampler s;
  s.min_filter = s.mag_filter = filter;
  s.wrap_s = s.wrap_t = wrap;
  return s;
}

float red_texel(int i) {
  return static_cast<float>(i * 16) / 255.0f;
}

TEST(TextureSample, NearestPicksTheTexelUnderTheCoordinate) {
  const TextureImage image = ramp_image(4, 4);
  const TextureSampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.1f, 0.1f, 0).x, red_texel(0));
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.6f, 0.1f, 0).x, red_texel(2));
  EXPECT_FLOAT_EQ(sample_texture(image, s, 0.1f, 0.9f, 0).y, red_texel(3));
  // REPEAT: 1.3 is 0.3, −0.1 is 0.9.
  EXPECT_FLOAT_EQ(sample_texture(image, s, 1.3f, 0.1f, 0).x, red_texel(1));
  EXPECT_FLOAT_EQ(sample_texture(image, s, -0.1f, 0.1f, 0).x, red_texel(3));
}

TEST(TextureSample, WrapModesAtTheEdges) {
  const TextureImage image = ramp_image(4, 4);
  TextureSampler clamp = sampler(TextureFilter::kNearest, TextureWrap::kClamp);
  EXPECT_FLOAT_EQ(sample_texture(image, clamp, 7.0f, 0.1f, 0).x, red_texel(3));
  EXPECT_FLOAT_EQ(sample_texture(image, clamp, -7.0f, 0.1f, 0).x, red_texel(0));
  // Linear CLAMP at s = 0 averages texel 0 with the border colour.
  clamp = sampler(TextureFilter::kLinear, TextureWrap::kClamp);
  clamp.border_color = {1, 1, 1, 1};
  EXPECT_NEAR(sample_texture(image, clamp, 0.0f, 0.5f, 0).x, 0.5f * (red_texel(0) + 1.0f), 1e-6);
  // CLAMP_TO_EDGE never reaches the border.
  TextureSampler edge = sampler(TextureFilter::kLinear, TextureWrap::kClampToEdge);
  edge.border_color = {1, 1, 1, 1};
  EXPECT_FLOAT_EQ(sample_texture(image, edge, 0.0f, 0.5f, 0).x, red_texel(0));
  EXPECT_FLOAT_EQ(sample_texture(image, edge, 1.0f, 0.5f, 0).x, red_texel(3));
  // CLAMP_TO_BORDER past the edge is the border colour only.
  TextureSampler border = sampler(TextureFilter::kNearest, TextureWrap::kClampToBorder);
  border.border_color = {0.25f, 0.5f, 0.75f, 1};
  EXPECT_FLOAT_EQ(sample_texture(image, border, 1.2f, 0.5f, 0).z, 0.75f);
  // MIRRORED_REPEAT: 1.1 mirrors to 0.9, 2.1 is 0.1.
  const TextureSampler mirror = sampler(TextureFilter::kNearest, TextureWrap::kMirroredRepeat);
  EXPECT_FLOAT_EQ(sample_texture(image, mirror, 1.1f, 0.1f, 0).x, red_texel(3));
  EXPECT_FLOAT_EQ(sample_texture(image, mirror, 2.1f, 0.1f, 0).x, red_texel(0));
}

TEST(TextureSample, LinearWeightsTheFourNeighbours) {
  const TextureImage image = ramp_image(4, 4);
  const TextureSampler s = sampler(TextureFilter::kLinear, TextureWrap::kRepeat);
  // u = 0.5·4 − ½ = 1.5: half of texel 1 and half of texel 2.
  EXPECT_NEAR(sample_texture(image, s, 0.5f, 0.5f, 0).x, 0.5f * (red_texel(1) + red_texel(2)),
              1e-6);
  // A quarter of the way: weights quantised to 1/256 (64/256 exactly).
  EXPECT_NEAR(sample_texture(image, s, 0.375f + 0.0625f, 0.5f, 0).x,
              0.75f * red_texel(1) + 0.25f * red_texel(2), 1e-6);
}

TEST(TextureSample, BorderTexelsAreUsedByClamp) {
  TextureImage image;
  TextureLevel level;
  level.width = 2;
  level.height = 2;
  level.border = 1;
  level.texels.assign(16, pack(255, 0, 0, 255));  // a red border around…
  for (int j = 1; j <= 2; ++j)
    for (int i = 1; i <= 2; ++i)
      level.texels[static_cast<size_t>(j * 4 + i)] = pack(0, 0, 255, 255);
  image.levels.push_back(level);
  TextureSampler s = sampler(TextureFilter::kLinear, TextureWrap::kClamp);
  s.border_color = {0, 1, 0, 1};  // …not the border colour
  const Vec4 edge = sample_texture(image, s, 0.0f, 0.5f, 0);
  EXPECT_NEAR(edge.x, 0.5f, 1e-6);
  EXPECT_NEAR(edge.y, 0.0f, 1e-6);
  EXPECT_NEAR(edge.z, 0.5f, 1e-6);
}

TextureImage mipmapped(int size) {
  TextureImage image;
  for (int level = 0; size >> level >= 1; ++level) {
    TextureLevel l;
    l.width = l.height = size >> level;
    l.texels.assign(static_cast<size_t>(l.width * l.height), pack(level * 40, 0, 0, 255));
    image.levels.push_back(l);
  }
  return image;
}

TEST(TextureSample, MipmapLevelSelection) {
  const TextureImage image = mipmapped(16);
  TextureSampler s = sampler(TextureFilter::kNearestMipmapNearest, TextureWrap::kRepeat);
  s.mag_filter = TextureFilter::kNearest;
  s.max_level = 4;
  auto level_of = [&](float lod) {
    return std::lround(sample_texture(image, s, 0.5f, 0.5f, lod).x * 255.0f / 40.0f);
  };
  EXPECT_EQ(level_of(0.4f), 0);
  EXPECT_EQ(level_of(0.6f), 1);  // ⌈λ + ½⌉ − 1
  EXPECT_EQ(level_of(1.6f), 2);
  EXPECT_EQ(level_of(30.0f), 4);  // clamped to the last level
  s.min_filter = TextureFilter::kNearestMipmapLinear;
  EXPECT_NEAR(sample_texture(image, s, 0.5f, 0.5f, 1.5f).x, (40.0f + 80.0f) / 2 / 255.0f, 1e-6);
  // ρ of a 16-texel texture stepping 1/4 of it per pixel is 4: λ = 2.
  EXPECT_FLOAT_EQ(texture_lod(image, s, 0.25f, 0, 0, 0), 2.0f);
  // Between powers of two, llvmpipe's linear log2 of ρ²: ρ = 1.5 → ½ · (1 + 0.125).
  EXPECT_FLOAT_EQ(texture_lod(image, s, 1.5f / 16, 0, 0, 0), 0.5625f);
  // NaN coordinates and λ never leave the texture.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Vec4 v = sample_texture(image, s, nan, nan, nan);
  EXPECT_TRUE(std::isfinite(v.x));
}

TEST(TextureEnv, ClassicFunctionsFollowTheTables) {
  TextureUnit unit;
  unit.env_color = {0.5f, 0.5f, 0.5f, 0.5f};
  const Vec4 f{0.8f, 0.6f, 0.4f, 0.5f};
  const std::array<Vec4, kMaxTextureUnits> texels{Vec4{0.5f, 0.25f, 1.0f, 0.5f}};
  const TextureEnvInputs in{f, f, texels, 0};
  auto env = [&](TextureEnvMode mode, TextureBaseFormat format) {
    unit.env_mode = mode;
    return apply_texture_env(unit, format, in);
  };
  EXPECT_EQ(env(TextureEnvMode::kModulate, TextureBaseFormat::kRgba),
            (Vec4{0.4f, 0.15f, 0.4f, 0.25f}));
  EXPECT_EQ(env(TextureEnvMode::kModulate, TextureBaseFormat::kRgb),
            (Vec4{0.4f, 0.15f, 0.4f, 0.5f}));
  // An alpha texture leaves the colour alone.
  EXPECT_EQ(env(TextureEnvMode::kReplace, TextureBaseFormat::kAlpha),
            (Vec4{0.8f, 0.6f, 0.4f, 0.5f}));
  EXPECT_EQ(
      env(TextureEnvMode::kDecal, TextureBaseFormat::kRgba),
      (Vec4{0.8f * 0.5f + 0.5f * 0.5f, 0.6f * 0.5f + 0.25f * 0.5f, 0.4f * 0.5f + 0.5f, 0.5f}));
  EXPECT_EQ(env(TextureEnvMode::kAdd, TextureBaseFormat::kRgb), (Vec4{1.0f, 0.85f, 1.0f, 0.5f}));
  const Vec4 blend = env(TextureEnvMode::kBlend, TextureBaseFormat::kIntensity);
  EXPECT_FLOAT_EQ(blend.w, 0.5f * 0.5f + 0.5f * 0.5f);  // intensity blends alpha too
}

TEST(TextureEnv, CombineFunctions) {
  TextureUnit unit;
  unit.env_mode = TextureEnvMode::kCombine;
  unit.combine.rgb = CombineFunction::kInterpolate;
  unit.combine.rgb_scale = 2.0f;
  unit.env_color = {0, 0, 0, 0.25f};
  const Vec4 f{0.2f, 0.2f, 0.2f, 1.0f};
  const std::array<Vec4, kMaxTextureUnits> texels{Vec4{0.4f, 0.4f, 0.4f, 1.0f}};
  const Vec4 out = apply_texture_env(unit, TextureBaseFormat::kRgba, {f, f, texels, 0});
  // (0.4·0.25 + 0.2·0.75)·2 = 0.5; alpha MODULATE 1·1.
  EXPECT_NEAR(out.x, 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(out.w, 1.0f);
  unit.combine.rgb = CombineFunction::kDot3Rgba;
  unit.combine.rgb_scale = 1.0f;
  const Vec4 dot = apply_texture_env(unit, TextureBaseFormat::kRgba, {f, f, texels, 0});
  // 4·3·(−0.1·−0.3) = 0.36 in every channel, alpha too.
  EXPECT_NEAR(dot.x, 0.36f, 1e-6);
  EXPECT_NEAR(dot.w, 0.36f, 1e-6);
}

TEST(TextureCoordinates, GenerationAndMatrix) {
  TextureUnit unit;
  unit.texgen[0] = {true, TexGenMode::kObjectLinear, {1, 2, 0, 1}, {}};
  unit.texgen[1] = {true, TexGenMode::kEyeLinear, {}, {0, 0, -1, 0}};
  const Vec4 t = texture_coordinates(unit, {9, 9, 9, 1}, {1, 1, 5, 1}, {0, 0, -3, 1}, {0, 0, 1});
  EXPECT_EQ(t, (Vec4{4, 3, 9, 1}));
  // Sphere map of a vertex straight ahead with the normal facing the eye:
  // r = (0, 0, 1), m = 4, s = t = ½.
  TextureUnit sphere;
  sphere.texgen[0] = {true, TexGenMode::kSphereMap, {}, {}};
  sphere.texgen[1] = {true, TexGenMode::kSphereMap, {}, {}};
  const Vec4 st = texture_coordinates(sphere, {}, {}, {0, 0, -2, 1}, {0, 0, 1});
  EXPECT_FLOAT_EQ(st.x, 0.5f);
  EXPECT_FLOAT_EQ(st.y, 0.5f);
  unit.matrix = translate(Vec3{1, 0, 0});
  unit.matrix_is_identity = false;
  EXPECT_EQ(texture_coordinates(unit, {9, 9, 9, 1}, {1, 1, 5, 1}, {0, 0, -3, 1}, {0, 0, 1}),
            (Vec4{5, 3, 9, 1}));
}

// A 2 × 2 checkerboard, NEAREST, REPLACE.
std::shared_ptr<TextureImage> checker() {
  auto image = std::make_shared<TextureImage>();
  TextureLevel level;
  level.width = level.height = 2;
  level.texels = {pack(255, 0, 0, 255), pack(0, 255, 0, 255), pack(0, 0, 255, 255),
                  pack(255, 255, 255, 255)};
  image->levels.push_back(level);
  return image;
}

VertexInput textured(float x, float y, float s, float t) {
  VertexInput v = vertex(x, y);
  v.texcoords[0] = {s, t, 0, 1};
  return v;
}

// An 8 × 8 window textured by the checkerboard, NEAREST, REPLACE.
DrawState checker_state() {
  DrawState state = window_state(8, 8);
  state.textures[0].image = checker();
  state.textures[0].sampler = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  state.textures[0].env_mode = TextureEnvMode::kReplace;
  return state;
}

TEST(TexturedDraw, QuadShowsTheTexture) {
  TestTarget target(8, 8);
  DrawState state = checker_state();
  Pipeline pipeline(1);
  testing::draw(
      pipeline, state, Primitive::kQuads,
      {textured(0, 0, 0, 0), textured(8, 0, 1, 0), textured(8, 8, 1, 1), textured(0, 8, 0, 1)},
      target);
  EXPECT_EQ(target.color(1, 1), (Vec4{1, 0, 0, 1}));
  EXPECT_EQ(target.color(6, 1), (Vec4{0, 1, 0, 1}));
  EXPECT_EQ(target.color(1, 6), (Vec4{0, 0, 1, 1}));
  EXPECT_EQ(target.color(6, 6), (Vec4{1, 1, 1, 1}));
  // Modulated by the vertex colour; a disabled unit passes it through.
  state.textures[0].env_mode = TextureEnvMode::kModulate;
  std::vector<VertexInput> quad{textured(0, 0, 0, 0), textured(8, 0, 1, 0), textured(8, 8, 1, 1),
                                textured(0, 8, 0, 1)};
  for (VertexInput& v : quad) v.color = {0, 0, 1, 1};
  testing::draw(pipeline, state, Primitive::kQuads, quad, target);
  EXPECT_EQ(target.color(1, 1), (Vec4{0, 0, 0, 1}));
  EXPECT_EQ(target.color(1, 6), (Vec4{0, 0, 1, 1}));
  state.textures[0].image = nullptr;
  testing::draw(pipeline, state, Primitive::kQuads, quad, target);
  EXPECT_EQ(target.color(1, 1), (Vec4{0, 0, 1, 1}));
}

TEST(TexturedDraw, PointsAndLinesTakeTheirCoordinates) {
  TestTarget target(8, 8);
  DrawState state = checker_state();
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kPoints, {textured(2.5f, 2.5f, 0.75f, 0.25f)}, target);
  EXPECT_EQ(target.color(2, 2), (Vec4{0, 1, 0, 1}));
  testing::draw(pipeline, state, Primitive::kLines,
                {textured(0, 5.5f, 0.25f, 0.75f), textured(8, 5.5f, 0.25f, 0.75f)}, target);
  EXPECT_EQ(target.color(4, 5), (Vec4{0, 0, 1, 1}));
}

}  // namespace
}  // namespace candela::pipeline
