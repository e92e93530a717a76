// Scenes shared by the lighting tests: a dark scene in which only the term a
// test turns on contributes, and the light set-ups several tests reuse.
#pragma once

#include <gtest/gtest.h>

#include "shade/lighting.hpp"

namespace candela::shade::test_scenes {

inline constexpr float kTolerance = 1e-5f;

inline void expect_rgba(Vec4 actual, Vec4 expected, float tolerance = kTolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
  EXPECT_NEAR(actual.w, expected.w, tolerance);
}

inline constexpr Vec4 kBlack{0.0f, 0.0f, 0.0f, 1.0f};
inline constexpr Vec4 kWhite{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr Vec4 gray(float v) {
  return {v, v, v, 1.0f};
}

// A scene that contributes nothing: no global ambient, a black material,
// every light black and disabled, colours not clamped. Each test turns on
// only the term it checks.
inline LightingParameters dark_scene() {
  LightingParameters p;
  p.model.ambient = kBlack;
  p.model.clamp_color = false;
  p.front = Material{kBlack, kBlack, kBlack, kBlack, 0.0f};
  p.back = p.front;
  for (Light& light : p.lights) light = initial_light(1);
  return p;
}

// Light 0 as a white directional light from `direction`, diffuse and specular only.
inline Light& white_directional(LightingParameters& p, Vec3 direction) {
  Light& light = p.lights[0];
  light.enabled = true;
  light.diffuse = kWhite;
  light.specular = kWhite;
  light.position = Vec4{direction, 0.0f};
  return light;
}

inline constexpr Vec3 kOrigin{0.0f, 0.0f, 0.0f};
inline constexpr Vec3 kUp{0.0f, 0.0f, 1.0f};  // normal facing the infinite viewer

inline Vec4 primary(const LightingParameters& p, Vec3 position = kOrigin, Vec3 normal = kUp,
                    Face face = Face::kFront) {
  return light_point(p, face, position, normal).primary;
}

// A white point light at distance 2 straight above the origin (n·VP = 1).
inline LightingParameters point_light_scene(float k0, float k1, float k2) {
  LightingParameters p = dark_scene();
  Light& light = white_directional(p, {});
  light.position = {0.0f, 0.0f, 4.0f, 2.0f};  // homogeneous: the point (0, 0, 2)
  light.ambient = kWhite;
  light.constant_attenuation = k0;
  light.linear_attenuation = k1;
  light.quadratic_attenuation = k2;
  p.front.diffuse = gray(0.5f);
  p.front.ambient = gray(0.5f);
  return p;
}

}  // namespace candela::shade::test_scenes
