// A light source of the OpenGL 1.x fixed-function pipeline, as the state that
// glLight* sets (OpenGL 2.1 spec §2.14.1, "Lighting parameters", table 2.11;
// initial values from table 6.x "Lighting (see also table 2.11)").
//
// Consumes: nothing (a plain value the GL API fills in).
// Produces: the per-light inputs of the lighting equation in shade/lighting.hpp.
//
// Contract:
// - `position` and `spot_direction` are in EYE space: the GL API transforms
//   them by the modelview matrix current at the glLight call; the lighting
//   code uses them as stored.
// - position.w == 0: a directional light shining from the direction
//   position.xyz (towards the origin); no attenuation. position.w != 0: a
//   positional light at position.xyz / position.w.
// - spot_cutoff in degrees, in [0, 90] or exactly 180 (not a spot). The GL API
//   rejects other values; the lighting code treats anything >= 180 as 180.
// - Attenuation coefficients are non-negative (the GL API rejects negative
//   ones); they apply to positional lights only.
#pragma once

#include "core/vec.hpp"

namespace candela::shade {

// The number of lights every implementation supports (GL_MAX_LIGHTS >= 8).
inline constexpr int kMaxLights = 8;

// The spot cutoff meaning "uniform light in all directions".
inline constexpr float kNoSpotCutoff = 180.0f;

struct Light {
  Vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};    // light 0: (1, 1, 1, 1)
  Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};   // light 0: (1, 1, 1, 1)
  Vec4 position{0.0f, 0.0f, 1.0f, 0.0f};   // eye space; w = 0 directional
  Vec3 spot_direction{0.0f, 0.0f, -1.0f};  // eye space; need not be unit
  float spot_exponent = 0.0f;              // [0, 128]
  float spot_cutoff = kNoSpotCutoff;       // degrees: [0, 90] or 180
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;
  bool enabled = false;
};

// The GL initial state of light `index` (0 ≤ index < kMaxLights): light 0
// has white diffuse and specular, the others black. Not enabled.
constexpr Light initial_light(int index) {
  Light light;
  if (index == 0) {
    light.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};
    light.specular = {1.0f, 1.0f, 1.0f, 1.0f};
  }
  return light;
}

constexpr bool is_directional(const Light& light) {
  return light.position.w == 0.0f;
}
constexpr bool is_spot(const Light& light) {
  return light.spot_cutoff < kNoSpotCutoff;
}

}  // namespace candela::shade
