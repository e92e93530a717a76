// Positional lights and spotlights in the OpenGL 1.x lighting equation (OpenGL
// 2.1 §2.14.1): attenuation, spot cone and exponent, all terms together, and
// degenerate geometry. Every
// expected value is worked out by hand in the comment beside it, with the
// geometry chosen so the numbers are exact or short.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "shade/lighting.hpp"
#include "shade/lighting_scenes.hpp"

namespace candela::shade {
namespace {

using namespace test_scenes;  // NOLINT(google-build-using-namespace): test helpers

TEST(Lighting, PointLightAttenuationEachCoefficient) {
  // Unattenuated: ambient 0.5 + diffuse 0.5 · 1 = 1.
  EXPECT_NEAR(primary(point_light_scene(1, 0, 0)).x, 1.0f, kTolerance);
  EXPECT_NEAR(primary(point_light_scene(4, 0, 0)).x, 0.25f, kTolerance);        // 1/4
  EXPECT_NEAR(primary(point_light_scene(0, 1, 0)).x, 0.5f, kTolerance);         // 1/(1·2)
  EXPECT_NEAR(primary(point_light_scene(0, 0, 1)).x, 0.25f, kTolerance);        // 1/(1·2²)
  EXPECT_NEAR(primary(point_light_scene(1, 1, 1)).x, 1.0f / 7.0f, kTolerance);  // 1/(1+2+4)
}

TEST(Lighting, PointLightDirectionDependsOnThePoint) {
  LightingParameters p = point_light_scene(1, 0, 0);
  p.front.ambient = kBlack;
  // From (1.5, 0, 0) the light at (0, 0, 2) is along (-0.6, 0, 0.8): n·VP = 0.8.
  EXPECT_NEAR(primary(p, {1.5f, 0.0f, 0.0f}).x, 0.4f, kTolerance);
}

// A white spot at (0, 0, 1) pointing down -z; the point (x, 0, 0) is at angle
// atan(x) off the axis. n = (0,0,1), so n·VP = cos of that angle.
LightingParameters spot_scene(float cutoff, float exponent) {
  LightingParameters p = dark_scene();
  Light& light = white_directional(p, {});
  light.position = {0.0f, 0.0f, 1.0f, 1.0f};
  light.spot_direction = {0.0f, 0.0f, -3.0f};  // not unit on purpose
  light.spot_cutoff = cutoff;
  light.spot_exponent = exponent;
  p.front.diffuse = kWhite;
  return p;
}

TEST(Lighting, SpotExponents) {
  // At (0.75, 0, 0): VP = (-0.6, 0, 0.8), −VP·ŝ = 0.8, distance 1.25 (k0 = 1).
  const Vec3 point{0.75f, 0.0f, 0.0f};
  EXPECT_NEAR(primary(spot_scene(45, 0), point).x, 0.8f, kTolerance);          // 1 · 0.8
  EXPECT_NEAR(primary(spot_scene(45, 2), point).x, 0.512f, kTolerance);        // 0.64 · 0.8
  EXPECT_NEAR(primary(spot_scene(45, 128), point).x, 3.1521605e-13f, 1e-16f);  // 0.8^129
  EXPECT_NEAR(primary(spot_scene(180, 128), point).x, 0.8f, kTolerance);       // not a spot
}

TEST(Lighting, SpotCutoffEdges) {
  // Cutoff 45°: the edge is at x = 1 (tan 45°).
  EXPECT_GT(primary(spot_scene(45, 0), {0.98f, 0.0f, 0.0f}).x, 0.7f);  // n·VP = 0.714
  expect_rgba(primary(spot_scene(45, 0), {1.02f, 0.0f, 0.0f}), {0.0f, 0.0f, 0.0f, 1.0f});
  // Outside the cone the light's ambient vanishes too (spot_i multiplies it).
  LightingParameters p = spot_scene(45, 0);
  p.lights[0].ambient = kWhite;
  p.front.ambient = kWhite;
  EXPECT_EQ(primary(p, {1.02f, 0.0f, 0.0f}).x, 0.0f);
  // Cutoff 0: only the exact axis is lit.
  EXPECT_NEAR(primary(spot_scene(0, 0), kOrigin).x, 1.0f, kTolerance);
  EXPECT_EQ(primary(spot_scene(0, 0), {0.01f, 0.0f, 0.0f}).x, 0.0f);
  // Cutoff 180 lights even points behind the spot direction.
  LightingParameters behind = spot_scene(180, 10);
  EXPECT_NEAR(primary(behind, {0.0f, 0.0f, 2.0f}, -kUp).x, 1.0f, kTolerance);
}

TEST(Lighting, SpotCutoffNinetyIncludesTheBoundaryPlane) {
  LightingParameters p = dark_scene();
  Light& light = white_directional(p, {});
  light.position = {0.0f, 0.0f, 0.0f, 1.0f};
  light.spot_direction = {1.0f, 0.0f, 0.0f};
  light.spot_cutoff = 90.0f;
  p.front.diffuse = kWhite;
  // (0,0,-1) is exactly 90° off the spot axis: −VP·ŝ = 0 ≥ cos 90° = 0, so
  // inside; exponent 0 gives spot = 1 and n·VP = 1.
  EXPECT_NEAR(primary(p, {0.0f, 0.0f, -1.0f}).x, 1.0f, kTolerance);
  EXPECT_EQ(primary(p, {-0.01f, 0.0f, -1.0f}).x, 0.0f);
}

TEST(Lighting, SpotFactorAppliesToDirectionalLights) {
  LightingParameters p = dark_scene();
  Light& light = white_directional(p, {0.0f, 0.0f, 1.0f});
  light.spot_cutoff = 30.0f;
  p.front.diffuse = kWhite;
  light.spot_direction = {0.0f, 0.0f, -1.0f};  // −VP·ŝ = 1 ≥ cos 30°
  EXPECT_NEAR(primary(p).x, 1.0f, kTolerance);
  p.lights[0].spot_direction = {1.0f, 0.0f, 0.0f};  // −VP·ŝ = 0 < cos 30°
  EXPECT_EQ(primary(p).x, 0.0f);
}

TEST(Lighting, AllTermsTogetherAtOnePoint) {
  LightingParameters p = dark_scene();
  p.model.ambient = gray(0.2f);
  p.model.local_viewer = true;
  p.front = Material{gray(0.5f), gray(0.5f), kWhite, gray(0.1f), 2.0f};
  Light& light = p.lights[0];
  light =
      Light{kWhite, kWhite, kWhite, {0, 0, 1, 1}, {0, 0, -1}, 2.0f, 60.0f, 0.0f, 0.0f, 1.0f, true};
  // At (0.75, 0, 0): VP = (−0.6, 0, 0.8), d = 1.25, att = 1/d² = 0.64;
  // −VP·ŝ = 0.8 ≥ cos 60°, spot = 0.8² = 0.64. Eye direction (−1, 0, 0):
  // h = (−1.6, 0, 0.8), n·ĥ = 0.8/√3.2 = 1/√5, squared 0.2.
  // Light: 0.64·0.64·(0.5 + 0.5·0.8 + 0.2) = 0.45056;
  // plus emission 0.1 and global ambient 0.2·0.5 = 0.1.
  expect_rgba(primary(p, {0.75f, 0.0f, 0.0f}), {0.65056f, 0.65056f, 0.65056f, 1.0f});
}

TEST(LightingRobustness, DegenerateGeometryGivesFiniteColours) {
  LightingParameters p = point_light_scene(0, 0, 0);  // all attenuation zero
  p.model.local_viewer = true;
  p.front.specular = kWhite;
  p.front.shininess = 10.0f;
  p.model.clamp_color = true;
  // The point is at the light and at the eye: VP and VP_e are zero vectors.
  const LitColor at_light = light_point(p, Face::kFront, {0.0f, 0.0f, 2.0f}, kUp);
  EXPECT_TRUE(std::isfinite(at_light.primary.x));
  EXPECT_EQ(light_point(p, Face::kFront, kOrigin, kUp).primary.x, 1.0f);  // huge, clamped
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const LitColor bad = light_point(p, Face::kFront, {nan, 0.0f, 0.0f}, {0.0f, nan, 1.0f});
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(std::isfinite(bad.primary[i]));
    EXPECT_TRUE(std::isfinite(bad.secondary[i]));
  }
}

TEST(LightingRobustness, AFarLightWithoutAttenuationAddsItsAmbientTermOnly) {
  // A light at 1e30: d² overflows float, so VP is zero (no diffuse), as in
  // Mesa; the unattenuated (1, 0, 0) coefficients are skipped, so 0 · ∞ never
  // makes the colour NaN: ambient 0.5 · 1 remains.
  LightingParameters p = point_light_scene(1, 0, 0);
  p.lights[0].position = {1e30f, 1e30f, 1e30f, 1.0f};
  EXPECT_NEAR(primary(p).x, 0.5f, kTolerance);
  // Attenuated by k2 alone: 1 / (1 + k2·∞) = 0, still not NaN.
  p.lights[0].quadratic_attenuation = 1.0f;
  EXPECT_NEAR(primary(p).x, 0.0f, kTolerance);
  // k0 = 2 alone: the zero k1 and k2 add nothing even though d = ∞
  // (0 · ∞ would be NaN): ambient 0.5 / 2.
  p.lights[0].quadratic_attenuation = 0.0f;
  p.lights[0].constant_attenuation = 2.0f;
  EXPECT_NEAR(primary(p).x, 0.25f, kTolerance);
}

}  // namespace
}  // namespace candela::shade
