// The OpenGL 1.x lighting equation term by term (OpenGL 2.1 §2.14.1). Every
// expected value is worked out by hand in the comment beside it, with the
// geometry chosen so the numbers are exact or short.
#include "shade/lighting.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "shade/lighting_scenes.hpp"

namespace candela::shade {
namespace {

using namespace test_scenes;  // NOLINT(google-build-using-namespace): test helpers

TEST(InitialState, LightsAndMaterialHaveTheGlInitialValues) {
  const Light light0 = initial_light(0), light5 = initial_light(5);
  expect_rgba(light0.diffuse, kWhite);
  expect_rgba(light0.specular, kWhite);
  expect_rgba(light5.diffuse, kBlack);
  expect_rgba(light5.specular, kBlack);
  expect_rgba(light0.ambient, kBlack);
  expect_rgba(light0.position, {0.0f, 0.0f, 1.0f, 0.0f});
  EXPECT_EQ(light0.spot_direction, (Vec3{0.0f, 0.0f, -1.0f}));
  EXPECT_EQ(light0.spot_cutoff, 180.0f);
  EXPECT_EQ(light0.constant_attenuation, 1.0f);
  EXPECT_FALSE(light0.enabled);
  const Material m;
  expect_rgba(m.ambient, gray(0.2f));
  expect_rgba(m.diffuse, gray(0.8f));
  expect_rgba(m.specular, kBlack);
  expect_rgba(m.emission, kBlack);
  EXPECT_EQ(m.shininess, 0.0f);
  const LightModel model;
  expect_rgba(model.ambient, gray(0.2f));
  EXPECT_FALSE(model.local_viewer || model.two_sided || model.separate_specular);
}

TEST(Lighting, DefaultStateWithNoLightIsGlobalAmbientTimesMaterialAmbient) {
  // 0.2 · 0.2 = 0.04; alpha = diffuse alpha 1.
  expect_rgba(primary(LightingParameters{}), {0.04f, 0.04f, 0.04f, 1.0f});
}

TEST(Lighting, DefaultLightZeroEnabledLightsAHeadOnSurface) {
  LightingParameters p;
  p.lights[0].enabled = true;
  // 0.04 ambient + (n·l = 1) · 0.8 · 1 = 0.84; no specular (material black).
  expect_rgba(primary(p), {0.84f, 0.84f, 0.84f, 1.0f});
}

TEST(Lighting, EmissionAlone) {
  LightingParameters p = dark_scene();
  p.front.emission = {0.1f, 0.2f, 0.3f, 1.0f};
  p.front.diffuse.w = 0.5f;
  expect_rgba(primary(p), {0.1f, 0.2f, 0.3f, 0.5f});
}

TEST(Lighting, GlobalAmbientTimesMaterialAmbientComponentwise) {
  LightingParameters p = dark_scene();
  p.model.ambient = {0.5f, 0.25f, 1.0f, 1.0f};
  p.front.ambient = {0.4f, 0.8f, 0.5f, 1.0f};
  expect_rgba(primary(p), {0.2f, 0.2f, 0.5f, 1.0f});  // diffuse alpha 1
}

TEST(Lighting, LightAmbientIsAddedRegardlessOfNormal) {
  LightingParameters p = dark_scene();
  p.lights[0].enabled = true;
  p.lights[0].ambient = {0.5f, 0.5f, 0.5f, 1.0f};
  p.front.ambient = {0.2f, 0.4f, 0.6f, 1.0f};
  // The normal faces away from the light: a_cm · a_cl = (0.1, 0.2, 0.3) anyway.
  expect_rgba(primary(p, kOrigin, -kUp), {0.1f, 0.2f, 0.3f, 1.0f});
}

TEST(Lighting, DirectionalDiffuseIsCosineWeighted) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.0f, 0.0f, 5.0f});  // not unit: only its direction counts
  p.front.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  expect_rgba(primary(p), gray(0.5f));
  // Normal 60° from the light: n·l = cos 60° = 0.5, so 0.25.
  expect_rgba(primary(p, kOrigin, {0.8660254f, 0.0f, 0.5f}), gray(0.25f));
  // Facing away: n ⊙ l = 0.
  expect_rgba(primary(p, kOrigin, -kUp), gray(0.0f));
}

TEST(Lighting, DirectionalSpecularUsesTheHalfVectorOfTheInfiniteViewer) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.6f, 0.0f, 0.8f});
  p.front.specular = kWhite;
  p.front.shininess = 2.0f;
  // h = l + (0,0,1) = (0.6, 0, 1.8), |h|² = 3.6; (n·ĥ)² = 1.8² / 3.6 = 0.9.
  expect_rgba(primary(p), {0.9f, 0.9f, 0.9f, 1.0f});
}

TEST(Lighting, ShininessZeroOneAndOneHundredTwentyEight) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.6f, 0.0f, 0.8f});
  p.front.specular = kWhite;
  // n·ĥ = 1.8 / √3.6 = 0.9486833.
  p.front.shininess = 0.0f;  // x^0 = 1
  EXPECT_NEAR(primary(p).x, 1.0f, kTolerance);
  p.front.shininess = 1.0f;
  EXPECT_NEAR(primary(p).x, 0.9486833f, kTolerance);
  p.front.shininess = 128.0f;  // 0.9^64 = 0.0011790185
  EXPECT_NEAR(primary(p).x, 0.0011790185f, 1e-7f);
}

TEST(Lighting, NoSpecularWhenTheLightIsAtOrBelowTheHorizon) {
  LightingParameters p = dark_scene();
  p.front.specular = kWhite;
  p.front.shininess = 1.0f;
  // Grazing light (n·l = 0): ĥ = (1,0,1)/√2 would give 0.707, but f = 0.
  white_directional(p, {1.0f, 0.0f, 0.0f});
  expect_rgba(primary(p), gray(0.0f));
  // Just below: n·l < 0 while n·ĥ > 0 still.
  white_directional(p, {1.0f, 0.0f, -0.1f});
  expect_rgba(primary(p), gray(0.0f));
  // Just above: the specular term comes back (the rule is what suppressed it).
  white_directional(p, {1.0f, 0.0f, 0.1f});
  EXPECT_GT(primary(p).x, 0.5f);
}

TEST(Lighting, LocalViewerChangesTheSpecular) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.0f, 0.0f, 1.0f});
  p.front.specular = kWhite;
  p.front.shininess = 2.0f;
  const Vec3 point{2.0f, 0.0f, -2.0f};
  // Infinite viewer: ĥ = (0,0,1) = n, so (n·ĥ)² = 1.
  EXPECT_NEAR(primary(p, point).x, 1.0f, kTolerance);
  // Local viewer: the eye direction is 45° from n, ĥ bisects it with the
  // light: n·ĥ = cos 22.5°, squared = (1 + cos 45°) / 2 = 0.8535534.
  p.model.local_viewer = true;
  EXPECT_NEAR(primary(p, point).x, 0.8535534f, kTolerance);
}

TEST(Lighting, DirectionalLightsAreNotAttenuated) {
  LightingParameters p = dark_scene();
  Light& light = white_directional(p, {0.0f, 0.0f, 1.0f});
  light.constant_attenuation = 4.0f;
  light.quadratic_attenuation = 3.0f;
  p.front.diffuse = kWhite;
  EXPECT_NEAR(primary(p, {0.0f, 0.0f, -10.0f}).x, 1.0f, kTolerance);
}

TEST(Lighting, TwoSidedBackFacesUseTheBackMaterialAndTheNegatedNormal) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.0f, 0.0f, 1.0f});
  p.front.diffuse = {1.0f, 0.0f, 0.0f, 0.5f};
  p.back.diffuse = {0.0f, 1.0f, 0.0f, 0.25f};
  const Vec3 away = -kUp;  // the normal of a face turned away from the light and viewer
  p.model.two_sided = true;
  expect_rgba(primary(p, kOrigin, away, Face::kBack), {0.0f, 1.0f, 0.0f, 0.25f});
  expect_rgba(primary(p, kOrigin, away, Face::kFront), {0.0f, 0.0f, 0.0f, 0.5f});
  // One-sided: a back face gets the front colour, lit with n as given.
  p.model.two_sided = false;
  expect_rgba(primary(p, kOrigin, away, Face::kBack), {0.0f, 0.0f, 0.0f, 0.5f});
  expect_rgba(primary(p, kOrigin, kUp, Face::kBack), {1.0f, 0.0f, 0.0f, 0.5f});
}

TEST(Lighting, SeparateSpecularMovesTheSpecularSumToTheSecondaryColour) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.6f, 0.0f, 0.8f});
  p.front.diffuse = {0.5f, 0.5f, 0.5f, 0.75f};
  p.front.specular = gray(0.5f);
  p.front.shininess = 2.0f;
  // Diffuse 0.5 · 0.8 = 0.4; specular 0.5 · 0.9 = 0.45.
  LitColor single = light_point(p, Face::kFront, kOrigin, kUp);
  expect_rgba(single.primary, {0.85f, 0.85f, 0.85f, 0.75f});
  expect_rgba(single.secondary, kBlack);
  p.model.separate_specular = true;
  LitColor separate = light_point(p, Face::kFront, kOrigin, kUp);
  expect_rgba(separate.primary, {0.4f, 0.4f, 0.4f, 0.75f});
  expect_rgba(separate.secondary, {0.45f, 0.45f, 0.45f, 1.0f});
}

TEST(Lighting, EightLightsSumAndDisabledOnesAreSkipped) {
  LightingParameters p = dark_scene();
  p.front.ambient = kWhite;
  for (int i = 0; i < kMaxLights; ++i) {
    p.lights[i].enabled = true;
    p.lights[i].ambient = gray(0.01f * static_cast<float>(i + 1));
  }
  EXPECT_EQ(prepare_lighting(p).light_count, 8);
  EXPECT_NEAR(primary(p).x, 0.36f, kTolerance);  // 0.01 · (1 + … + 8)
  p.lights[3].enabled = false;
  EXPECT_EQ(prepare_lighting(p).light_count, 7);
  EXPECT_NEAR(primary(p).x, 0.32f, kTolerance);  // without light 3's 0.04
}

TEST(Lighting, ClampingToUnitRange) {
  LightingParameters p = dark_scene();
  p.front.emission = {3.0f, -2.0f, 0.5f, 1.0f};
  p.front.diffuse.w = 1.5f;
  expect_rgba(primary(p), {3.0f, -2.0f, 0.5f, 1.5f});  // unclamped
  p.model.clamp_color = true;
  expect_rgba(primary(p), {1.0f, 0.0f, 0.5f, 1.0f});
}

TEST(Lighting, NonUnitNormalIsUsedAsGiven) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.0f, 0.0f, 1.0f});
  p.front.diffuse = kWhite;
  EXPECT_NEAR(primary(p, kOrigin, {0.0f, 0.0f, 0.5f}).x, 0.5f, kTolerance);
}

TEST(ReflectionVector, ClassicPhongSpecular) {
  LightingParameters p = dark_scene();
  white_directional(p, {0.6f, 0.0f, 0.8f});
  p.front.specular = kWhite;
  p.front.shininess = 2.0f;
  p.model.specular_model = SpecularModel::kReflectionVector;
  // r = 2(n·l)n − l = (−0.6, 0, 0.8); v = (0,0,1): (r·v)² = 0.64 (the half
  // vector gives 0.9 for the same geometry).
  EXPECT_NEAR(primary(p).x, 0.64f, kTolerance);
  // Local viewer at the mirror direction: the point (3, 0, −4) sees the eye
  // along (−0.6, 0, 0.8) = r, so r·v = 1.
  p.model.local_viewer = true;
  EXPECT_NEAR(primary(p, {3.0f, 0.0f, -4.0f}).x, 1.0f, kTolerance);
  // The same n·l ≤ 0 rule: light below the horizon, no specular.
  white_directional(p, {1.0f, 0.0f, -0.1f});
  EXPECT_EQ(primary(p, {3.0f, 0.0f, -4.0f}).x, 0.0f);
}

TEST(Lighting, BatchMatchesOnePointAtATime) {
  LightingParameters p;
  p.lights[0].enabled = true;
  p.lights[1] = p.lights[0];
  p.lights[1].position = {1.0f, 2.0f, 3.0f, 1.0f};
  p.front.specular = gray(0.7f);
  p.front.shininess = 20.0f;
  const PreparedLighting prepared = prepare_lighting(p);
  const std::vector<Vec3> positions{{0, 0, -1}, {1, 0, -2}, {0, 1, -3}};
  const std::vector<Vec3> normals{{0, 0, 1}, {0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}};
  std::vector<LitColor> out(3);
  light_vertices(prepared, Face::kFront, positions, normals, out);
  for (size_t i = 0; i < out.size(); ++i) {
    const LitColor one = light_face(prepared, Face::kFront, positions[i], normals[i]);
    EXPECT_EQ(out[i].primary, one.primary);
    EXPECT_EQ(out[i].secondary, one.secondary);
  }
}

}  // namespace
}  // namespace candela::shade
