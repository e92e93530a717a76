// Per-fragment Phong shading (ShadeModel::kPhong with lighting) through
// Pipeline::draw, against an independent reference: for each pixel centre,
// the eye ray meets the triangle's plane at the eye-space point P; its
// barycentrics in eye space interpolate the normal (that is what
// perspective-correct interpolation computes), and the pixel must equal
// shade::evaluate_lighting(P, normalise(n)) within 1/255.
#include "pipeline/fragment_phong.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/transform.hpp"
#include "pipeline/clip.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/pipeline_test_util.hpp"

namespace candela::pipeline {
namespace {

using testing::TestTarget;

constexpr int kSize = 64;
constexpr float kFrustumHalf = 0.5f, kNear = 1.0f, kFar = 10.0f;

shade::LightingParameters scene_lighting() {
  shade::LightingParameters p;
  p.lights[0].enabled = true;
  p.lights[0].position = {1.0f, 2.0f, 1.0f, 1.0f};  // positional, eye space
  p.lights[0].diffuse = {0.8f, 0.6f, 0.4f, 1.0f};
  p.lights[0].specular = {1, 1, 1, 1};
  p.lights[1].enabled = true;
  p.lights[1].position = {-0.3f, 0.2f, 1.0f, 0.0f};  // directional
  p.lights[1].diffuse = {0.1f, 0.2f, 0.3f, 1.0f};
  p.front.diffuse = {0.6f, 0.6f, 0.9f, 0.5f};
  p.front.specular = {1, 1, 1, 1};
  p.front.shininess = 20.0f;
  p.model.local_viewer = true;
  p.model.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
  return p;
}

DrawState phong_state() {
  DrawState state;
  state.viewport = {0, 0, kSize, kSize, 0.0, 1.0};
  state.projection = frustum(-kFrustumHalf, kFrustumHalf, -kFrustumHalf, kFrustumHalf, kNear, kFar);
  state.shade_model = ShadeModel::kPhong;
  state.lighting.enabled = true;
  state.lighting.prepared = shade::prepare_lighting(scene_lighting());
  return state;
}

struct EyeTriangle {
  std::array<Vec3, 3> positions;  // eye space (the modelview is the identity)
  std::array<Vec3, 3> normals;
};

std::vector<VertexInput> inputs(const EyeTriangle& t) {
  std::vector<VertexInput> v(3);
  for (size_t i = 0; i < 3; ++i) {
    v[i].position = {t.positions[i], 1.0f};
    v[i].normal = t.normals[i];
  }
  return v;
}

struct RayHit {
  bool inside = false;
  double ray_t = 0;  // 1 on the near plane
  Vec3d point;
  std::array<double, 3> barycentric{};
};

// The eye ray through pixel centre (px, py) against the triangle's plane.
RayHit hit(const EyeTriangle& t, int px, int py) {
  const double xd = 2.0 * (px + 0.5) / kSize - 1.0, yd = 2.0 * (py + 0.5) / kSize - 1.0;
  const Vec3d d{xd * kFrustumHalf, yd * kFrustumHalf, -kNear};
  std::array<Vec3d, 3> p;
  for (size_t i = 0; i < 3; ++i) p[i] = {t.positions[i].x, t.positions[i].y, t.positions[i].z};
  const Vec3d n = cross(p[1] - p[0], p[2] - p[0]);
  RayHit h;
  h.ray_t = dot(n, p[0]) / dot(n, d);
  h.point = d * h.ray_t;
  const double nn = dot(n, n);
  h.barycentric[0] = dot(cross(p[1] - h.point, p[2] - h.point), n) / nn;
  h.barycentric[1] = dot(cross(p[2] - h.point, p[0] - h.point), n) / nn;
  h.barycentric[2] = 1.0 - h.barycentric[0] - h.barycentric[1];
  // A margin keeps pixels whose centres are near an edge out of the test.
  h.inside = std::ranges::all_of(h.barycentric, [](double b) { return b > 0.02; });
  return h;
}

Vec4 reference_color(const shade::PreparedLighting& lighting, Vec3d point,
                     const std::array<double, 3>& b, const EyeTriangle& t) {
  Vec3d n{};
  for (size_t i = 0; i < 3; ++i) n += Vec3d{t.normals[i].x, t.normals[i].y, t.normals[i].z} * b[i];
  n = normalize(n);
  const shade::LitColor lit = shade::evaluate_lighting(
      lighting, lighting.front, {float(point.x), float(point.y), float(point.z)},
      {float(n.x), float(n.y), float(n.z)});
  return lit.primary;  // clamped by evaluate_lighting (clamp_color)
}

struct Comparison {
  int pixels = 0;
  float max_error = 0;
  float min_red = 1, max_red = 0;
};

// Draws `triangle` under Phong and compares every pixel whose centre is
// inside (and beyond the near plane by a margin) with the reference.
Comparison compare_with_reference(const EyeTriangle& triangle) {
  const DrawState state = phong_state();
  TestTarget target(kSize, kSize, 0, ColorFormat::kRgbaFloat);
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles, inputs(triangle), target);
  Comparison c;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const RayHit h = hit(triangle, x, y);
      if (!h.inside || h.ray_t < 1.02) continue;
      const Vec4 expected =
          reference_color(state.lighting.prepared, h.point, h.barycentric, triangle);
      const Vec4 actual = target.color(x, y);
      for (int k = 0; k < 4; ++k)
        c.max_error = std::max(c.max_error, std::abs(actual[k] - expected[k]));
      c.min_red = std::min(c.min_red, actual.x);
      c.max_red = std::max(c.max_red, actual.x);
      ++c.pixels;
    }
  }
  return c;
}

const EyeTriangle kSlanted{
    {Vec3{-1.5f, -1.0f, -3.0f}, Vec3{1.5f, -1.2f, -5.0f}, Vec3{0.0f, 1.5f, -4.0f}},
    {normalize(Vec3{-0.5f, -0.3f, 1.0f}), Vec3{0.6f, -0.2f, 0.8f},
     normalize(Vec3{0.1f, 0.7f, 0.7f})}};

TEST(PhongShading, PixelsAreTheLightingEquationAtTheInterpolatedPointAndNormal) {
  const Comparison c = compare_with_reference(kSlanted);
  EXPECT_GT(c.pixels, 500);
  EXPECT_LE(c.max_error, 1.0f / 255.0f);
  EXPECT_GT(c.max_red - c.min_red, 0.2f);  // the shading varies: the test can tell
}

// The reference above is perspective-correct; affine (window-space)
// interpolation of the same varyings differs from it by more than the
// tolerance on this triangle, so the comparison above can fail.
TEST(PhongShading, AffineInterpolationWouldMissTheReference) {
  const DrawState state = phong_state();
  const Mat4 projection = state.projection;
  std::array<Vec2d, 3> window;
  for (size_t i = 0; i < 3; ++i) {
    const Vec4 clip = projection * Vec4{kSlanted.positions[i], 1.0f};
    window[i] = {(clip.x / clip.w + 1.0) * kSize / 2, (clip.y / clip.w + 1.0) * kSize / 2};
  }
  float largest = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const RayHit h = hit(kSlanted, x, y);
      if (!h.inside) continue;
      const Vec2d q{x + 0.5, y + 0.5};
      const double area = cross(window[1] - window[0], window[2] - window[0]);
      const std::array<double, 3> affine{cross(window[1] - q, window[2] - q) / area,
                                         cross(window[2] - q, window[0] - q) / area,
                                         cross(window[0] - q, window[1] - q) / area};
      Vec3d point{};
      for (size_t i = 0; i < 3; ++i)
        point += Vec3d{kSlanted.positions[i].x, kSlanted.positions[i].y, kSlanted.positions[i].z} *
                 affine[i];
      const Vec4 a = reference_color(state.lighting.prepared, point, affine, kSlanted);
      const Vec4 b = reference_color(state.lighting.prepared, h.point, h.barycentric, kSlanted);
      for (int k = 0; k < 3; ++k) largest = std::max(largest, std::abs(a[k] - b[k]));
    }
  }
  EXPECT_GT(largest, 4.0f / 255.0f);
}

TEST(PhongShading, TriangleClippedByTheNearPlaneKeepsItsPerFragmentValues) {
  // Vertex 0 lies between the eye and the near plane (z = −1).
  const EyeTriangle crossing{
      {Vec3{-0.2f, -0.2f, -0.4f}, Vec3{1.5f, -1.0f, -4.0f}, Vec3{-1.0f, 1.2f, -3.0f}},
      {Vec3{0, 0, 1}, normalize(Vec3{0.5f, -0.5f, 0.7f}), normalize(Vec3{-0.6f, 0.4f, 0.7f})}};
  const Comparison c = compare_with_reference(crossing);
  EXPECT_GT(c.pixels, 300);
  EXPECT_LE(c.max_error, 1.0f / 255.0f);
  EXPECT_GT(c.max_red - c.min_red, 0.1f);
}

TEST(PhongShading, FragmentFunctionRenormalisesAndPicksTheBackMaterial) {
  shade::LightingParameters p = scene_lighting();
  p.back.diffuse = {0, 1, 0, 1};
  p.model.two_sided = true;
  VertexLighting vertex_lighting;
  vertex_lighting.enabled = true;
  vertex_lighting.prepared = shade::prepare_lighting(p);
  const PhongLighting lighting = make_phong_lighting(vertex_lighting);
  const Vec3 point{0, 0, -3}, n{0.1f, 0.2f, 0.6f};
  const Vec4 front = shade_phong_fragment(lighting, false, point, n * 3.0f, {});
  const Vec4 expected =
      shade::evaluate_lighting(lighting.prepared, lighting.prepared.front, point, normalize(n))
          .primary;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(front[k], expected[k], 1e-6f);
  const Vec4 back = shade_phong_fragment(lighting, true, point, n, {});
  const Vec4 expected_back =
      shade::evaluate_lighting(lighting.prepared, lighting.prepared.back, point, -normalize(n))
          .primary;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[k], expected_back[k], 1e-6f);
  EXPECT_NE(front, back);
}

TEST(PhongShading, ColorMaterialUsesTheInterpolatedColour) {
  DrawState state = phong_state();
  state.lighting.color_material = {true, true, false, false, true, true};
  TestTarget target(kSize, kSize, 0, ColorFormat::kRgbaFloat);
  std::vector<VertexInput> v = inputs(kSlanted);
  const std::array<Vec4, 3> colors{Vec4{1, 0, 0, 1}, Vec4{0, 1, 0, 1}, Vec4{0, 0, 1, 1}};
  for (size_t i = 0; i < 3; ++i) v[i].color = colors[i];
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles, v, target);
  int pixels = 0;
  for (int y = 0; y < kSize; y += 3) {
    for (int x = 0; x < kSize; x += 3) {
      const RayHit h = hit(kSlanted, x, y);
      if (!h.inside) continue;
      Vec4 color{};
      for (size_t i = 0; i < 3; ++i) color += colors[i] * static_cast<float>(h.barycentric[i]);
      Vec3d n{};
      for (size_t i = 0; i < 3; ++i)
        n += Vec3d{kSlanted.normals[i].x, kSlanted.normals[i].y, kSlanted.normals[i].z} *
             h.barycentric[i];
      n = normalize(n);
      shade::Material m = state.lighting.prepared.front;
      m.ambient = m.diffuse = color;
      const Vec4 expected =
          shade::evaluate_lighting(state.lighting.prepared, m,
                                   {float(h.point.x), float(h.point.y), float(h.point.z)},
                                   {float(n.x), float(n.y), float(n.z)})
              .primary;
      const Vec4 actual = target.color(x, y);
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(actual[k], expected[k], 1.0f / 255.0f) << x << "," << y;
      ++pixels;
    }
  }
  EXPECT_GT(pixels, 50);
}

TEST(PhongShading, WithoutLightingIsSmoothShading) {
  DrawState state = phong_state();
  state.lighting.enabled = false;
  std::vector<VertexInput> v = inputs(kSlanted);
  v[0].color = {1, 0, 0, 1};
  v[1].color = {0, 1, 0, 1};
  v[2].color = {0, 0, 1, 1};
  TestTarget phong(kSize, kSize), smooth(kSize, kSize);
  Pipeline pipeline(1);
  testing::draw(pipeline, state, Primitive::kTriangles, v, phong);
  state.shade_model = ShadeModel::kSmooth;
  testing::draw(pipeline, state, Primitive::kTriangles, v, smooth);
  EXPECT_EQ(phong.memory, smooth.memory);
  EXPECT_TRUE(phong.lit(kSize / 2, kSize / 2));
}

// Lines and points are lit per vertex (Gouraud) under Phong shading, and
// polygon outlines with them.
TEST(PhongShading, LinesPointsAndOutlinesAreGouraudShaded) {
  for (Primitive primitive : {Primitive::kLines, Primitive::kPoints, Primitive::kTriangles}) {
    DrawState state = phong_state();
    state.polygon_mode_front = state.polygon_mode_back = PolygonMode::kLine;
    std::vector<VertexInput> v = inputs(kSlanted);
    if (primitive == Primitive::kLines) v.pop_back();
    TestTarget phong(kSize, kSize), smooth(kSize, kSize);
    Pipeline pipeline(1);
    testing::draw(pipeline, state, primitive, v, phong);
    state.shade_model = ShadeModel::kSmooth;
    testing::draw(pipeline, state, primitive, v, smooth);
    EXPECT_EQ(phong.memory, smooth.memory) << static_cast<int>(primitive);
    EXPECT_NE(phong.memory, TestTarget(kSize, kSize).memory);
  }
}

// Clipped vertices get the Phong varyings that lerp_vertex would give them:
// random triangles across the view volume, clipped with their (proxy)
// varyings in ClipSpaceVertex::varyings, against phong_varyings_at.
TEST(PhongShading, ClippedVerticesGetTheVaryingsClippingInterpolates) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-3.0f, 3.0f), value(-1.0f, 1.0f);
  const ClipPlanes no_user_planes;
  int checked = 0;
  float largest = 0;
  for (int round = 0; round < 500; ++round) {
    std::array<ClipSpaceVertex, 3> t;
    std::array<PhongVertex, 3> phong;
    for (size_t i = 0; i < 3; ++i) {
      t[i].position = {coordinate(rng), coordinate(rng), coordinate(rng),
                       0.5f + 2.0f * std::abs(value(rng))};
      for (size_t k = 0; k < kPhongVaryingCount; ++k) t[i].varyings[k] = phong[i][k] = value(rng);
    }
    ClippedPolygon clipped;
    if (!clip_triangle(t[0], t[1], t[2], no_user_planes, clipped)) continue;
    for (const ClipSpaceVertex& v : clipped.vertices()) {
      const PhongVertex at =
          phong_varyings_at(v.position, {t[0].position, t[1].position, t[2].position},
                            {&phong[0], &phong[1], &phong[2]});
      for (size_t k = 0; k < kPhongVaryingCount; ++k)
        largest = std::max(largest, std::abs(at[k] - v.varyings[k]));
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_LT(largest, 1e-4f);
  // A triangle degenerate in clip space gets its first vertex's varyings.
  const PhongVertex a{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, b{}, c{};
  const Vec4 p{1, 1, 0, 2};
  EXPECT_EQ(phong_varyings_at({2, 2, 0, 4}, {p, p, p}, {&a, &b, &c}), a);
}

// Robustness: NaN and huge normals or positions never crash; a zero normal
// lights with ambient and emission only.
// §3.9 with a texture: under GL_SEPARATE_SPECULAR_COLOR the texture
// function takes the primary colour only and the specular (secondary)
// colour is added after it, per fragment as per vertex. A black texture
// under MODULATE leaves exactly the highlight; with the single colour
// model the highlight is modulated away too.
TEST(PhongShading, TexturedSeparateSpecularAddsTheHighlightAfterTheTexture) {
  auto black = std::make_shared<TextureImage>();
  TextureLevel level;
  level.width = level.height = 1;
  level.texels = {0xFF000000u};  // R 0, G 0, B 0, A 255
  black->levels.push_back(level);
  for (bool separate : {true, false}) {
    for (ShadeModel shading : {ShadeModel::kPhong, ShadeModel::kSmooth}) {
      DrawState state = phong_state();
      state.shade_model = shading;
      shade::LightingParameters lighting = scene_lighting();
      lighting.model.separate_specular = separate;
      lighting.front.shininess = 1.0f;  // a broad highlight: the vertices have it too
      state.lighting.prepared = shade::prepare_lighting(lighting);
      state.textures[0].image = black;
      state.textures[0].env_mode = TextureEnvMode::kModulate;
      TestTarget target(kSize, kSize);
      Pipeline pipeline(1);
      testing::draw(pipeline, state, Primitive::kTriangles, inputs(kSlanted), target);
      float brightest = 0.0f;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) brightest = std::max(brightest, target.color(x, y).x);
      if (separate)
        EXPECT_GT(brightest, 0.2f) << static_cast<int>(shading);
      else
        EXPECT_EQ(brightest, 0.0f) << static_cast<int>(shading);
    }
  }
}

TEST(PhongShading, DegenerateInputDoesNotCrash) {
  for (float bad : {std::nanf(""), 1e30f, -1e30f, 0.0f}) {
    DrawState state = phong_state();
    EyeTriangle t = kSlanted;
    t.normals[1] = {bad, bad, bad};
    t.positions[2].x = bad == 0.0f ? 0.0f : bad;
    TestTarget target(kSize, kSize, 24, ColorFormat::kRgba8);
    state.depth_test_enabled = true;
    Pipeline pipeline(2);
    testing::draw(pipeline, state, Primitive::kTriangles, inputs(t), target);
  }
  const PhongLighting lighting = make_phong_lighting(phong_state().lighting);
  const Vec4 zero = shade_phong_fragment(lighting, false, {0, 0, -2}, {0, 0, 0}, {});
  // Global ambient (0.1) × material ambient (0.2); the lights' ambient is 0.
  EXPECT_NEAR(zero.x, 0.02f, 1e-6f);
  EXPECT_NEAR(zero.w, 0.5f, 1e-6f);  // the diffuse alpha
}

}  // namespace
}  // namespace candela::pipeline
