// Surface material and light model of the OpenGL 1.x fixed-function pipeline,
// as glMaterial* and glLightModel* set them (OpenGL 2.1 spec §2.14.1, table
// 2.11; initial values from table 6.x), and the bundle of all lighting state
// the lighting equation reads.
//
// Consumes: nothing (plain values the GL API, the scene reader or the ray
//   tracer fill in).
// Produces: the inputs of shade/lighting.hpp.
#pragma once

#include <array>

#include "core/vec.hpp"
#include "shade/light.hpp"

namespace candela::shade {

struct Material {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};  // its alpha is the lit alpha
  Vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  Vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess = 0.0f;  // [0, 128] through the GL API
};

// How the specular term is computed. kHalfVector is OpenGL's (Blinn 1977,
// (n·ĥ)^s); kReflectionVector is Phong's original (Phong 1975, (r·v)^s with
// r the mirror of the light direction about n), offered for the ray tracer
// and for teaching. A Candela extension: GL state always selects kHalfVector.
enum class SpecularModel { kHalfVector, kReflectionVector };

struct LightModel {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};  // GL_LIGHT_MODEL_AMBIENT (a_cs)
  bool local_viewer = false;             // GL_LIGHT_MODEL_LOCAL_VIEWER (v_bs)
  bool two_sided = false;                // GL_LIGHT_MODEL_TWO_SIDE (t_bs)
  bool separate_specular = false;        // COLOR_CONTROL == SEPARATE_SPECULAR_COLOR
  // GL 2.1 CLAMP_VERTEX_COLOR (initially TRUE): the lit colours are clamped
  // to [0, 1] (§2.14.6). False returns the unclamped sums.
  bool clamp_color = true;
  SpecularModel specular_model = SpecularModel::kHalfVector;  // Candela extension
};

// All the state the lighting equation reads, as the GL context holds it.
struct LightingParameters {
  std::array<Light, kMaxLights> lights{initial_light(0), initial_light(1), initial_light(2),
                                       initial_light(3), initial_light(4), initial_light(5),
                                       initial_light(6), initial_light(7)};
  LightModel model;
  Material front;
  Material back;
};

}  // namespace candela::shade
