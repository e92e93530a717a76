#include "shade/lighting.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace candela::shade {
namespace {

// cos of an angle in degrees, exact at the ends of the GL range so that the
// cutoff 90 boundary (n·ŝ = 0) is inside, as "≥ cos(90°) = 0" says.
float cos_degrees(float degrees) {
  if (degrees == 90.0f) return 0.0f;
  if (degrees == 0.0f) return 1.0f;
  return static_cast<float>(std::cos(static_cast<double>(degrees) * std::numbers::pi / 180.0));
}

PreparedLight prepare_light(const Light& light) {
  PreparedLight prepared;
  prepared.ambient = light.ambient;
  prepared.diffuse = light.diffuse;
  prepared.specular = light.specular;
  prepared.positional = light.position.w != 0.0f;
  prepared.position = prepared.positional ? light.position.xyz() / light.position.w
                                          : normalize(light.position.xyz());
  prepared.spot_direction = normalize(light.spot_direction);
  prepared.spot_exponent = light.spot_exponent;
  prepared.spot = light.spot_cutoff < kNoSpotCutoff;
  prepared.cos_cutoff = prepared.spot ? cos_degrees(light.spot_cutoff) : -1.0f;
  prepared.constant_attenuation = light.constant_attenuation;
  prepared.linear_attenuation = light.linear_attenuation;
  prepared.quadratic_attenuation = light.quadratic_attenuation;
  // The initial coefficients (1, 0, 0) give exactly 1: skipped, as Mesa's
  // fixed-function program does, so an infinite distance cannot make NaN.
  prepared.attenuated = !(light.constant_attenuation == 1.0f && light.linear_attenuation == 0.0f &&
                          light.quadratic_attenuation == 0.0f);
  return prepared;
}

// x^s for x ≥ 0, with 0^0 = 1 (shininess or exponent 0 gives a factor of 1).
float power(float x, float s) {
  return s == 0.0f ? 1.0f : std::pow(x, s);
}

Vec3 rgb_product(Vec4 a, Vec4 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// [0, 1], NaN to 0.
float clamp_unit(float x) {
  return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}
Vec4 clamp_unit(Vec4 c) {
  return {clamp_unit(c.x), clamp_unit(c.y), clamp_unit(c.z), clamp_unit(c.w)};
}

struct LightSums {
  Vec3 ambient_diffuse;
  Vec3 specular;
};

// The specular base (n ⊙ ĥ) or (r ⊙ v) for a light direction vp with n·vp > 0.
float specular_base(const LightModel& model, Vec3 n, Vec3 vp, float n_dot_vp, Vec3 to_eye) {
  if (model.specular_model == SpecularModel::kReflectionVector) {
    const Vec3 reflected = n * (2.0f * n_dot_vp) - vp;
    return std::max(dot(reflected, to_eye), 0.0f);
  }
  return std::max(dot(n, normalize(vp + to_eye)), 0.0f);
}

// att_i · spot_i, and the unit vector VP_i; returns false when the point is
// outside the spot cone (no contribution at all).
bool light_direction(const PreparedLight& light, Vec3 point, Vec3& vp, float& factor) {
  factor = 1.0f;
  if (light.positional) {
    const Vec3 to_light = light.position - point;
    // In float, as Mesa: a light beyond ~1e19 (legal, but past the 2^32 the
    // spec's §2.1.1 asks floats to hold) overflows d² to infinity and VP to
    // zero, so it adds its ambient term only.
    const float distance = length(to_light);
    vp = distance > 0.0f ? to_light / distance : Vec3{};
    if (light.attenuated) {
      // A zero coefficient contributes nothing even when d or d² is infinite
      // (0 · ∞ would be NaN).
      float denominator = light.constant_attenuation;
      if (light.linear_attenuation != 0.0f) denominator += light.linear_attenuation * distance;
      if (light.quadratic_attenuation != 0.0f)
        denominator += light.quadratic_attenuation * distance * distance;
      factor = 1.0f / std::max(denominator, FLT_MIN);
    }
  } else {
    vp = light.position;
  }
  if (light.spot) {
    const float cos_angle = -dot(vp, light.spot_direction);
    if (!(cos_angle >= light.cos_cutoff)) return false;
    factor *= power(std::max(cos_angle, 0.0f), light.spot_exponent);
  }
  return true;
}

void add_light(const PreparedLight& light, const LightModel& model, const Material& m, Vec3 point,
               Vec3 n, Vec3 to_eye, LightSums& sums) {
  Vec3 vp;
  float factor = 1.0f;
  if (!light_direction(light, point, vp, factor)) return;
  const float n_dot_vp = dot(n, vp);
  Vec3 term = rgb_product(m.ambient, light.ambient);
  if (n_dot_vp > 0.0f) {
    term += rgb_product(m.diffuse, light.diffuse) * n_dot_vp;
    const float base = specular_base(model, n, vp, n_dot_vp, to_eye);
    sums.specular += rgb_product(m.specular, light.specular) * (factor * power(base, m.shininess));
  }
  sums.ambient_diffuse += term * factor;
}

}  // namespace

PreparedLighting prepare_lighting(const LightingParameters& parameters) {
  PreparedLighting prepared;
  for (const Light& light : parameters.lights) {
    if (light.enabled) prepared.lights[prepared.light_count++] = prepare_light(light);
  }
  prepared.model = parameters.model;
  prepared.front = parameters.front;
  prepared.back = parameters.back;
  return prepared;
}

LitColor evaluate_lighting(const PreparedLighting& lighting, const Material& material,
                           Vec3 eye_position, Vec3 eye_normal) {
  const LightModel& model = lighting.model;
  const Vec3 to_eye = model.local_viewer ? normalize(-eye_position) : Vec3{0.0f, 0.0f, 1.0f};
  LightSums sums;
  for (int i = 0; i < lighting.light_count; ++i) {
    add_light(lighting.lights[i], model, material, eye_position, eye_normal, to_eye, sums);
  }
  Vec3 primary =
      material.emission.xyz() + rgb_product(material.ambient, model.ambient) + sums.ambient_diffuse;
  LitColor color{{}, {0.0f, 0.0f, 0.0f, 1.0f}};
  if (model.separate_specular) {
    color.secondary = Vec4{sums.specular, 1.0f};
  } else {
    primary += sums.specular;
  }
  color.primary = Vec4{primary, material.diffuse.w};
  if (model.clamp_color) {
    color.primary = clamp_unit(color.primary);
    color.secondary = clamp_unit(color.secondary);
  }
  return color;
}

LitColor light_face(const PreparedLighting& lighting, Face face, Vec3 eye_position,
                    Vec3 eye_normal) {
  if (face == Face::kBack && lighting.model.two_sided) {
    return evaluate_lighting(lighting, lighting.back, eye_position, -eye_normal);
  }
  return evaluate_lighting(lighting, lighting.front, eye_position, eye_normal);
}

void light_vertices(const PreparedLighting& lighting, Face face, std::span<const Vec3> positions,
                    std::span<const Vec3> normals, std::span<LitColor> out) {
  const size_t count = std::min({positions.size(), normals.size(), out.size()});
  for (size_t i = 0; i < count; ++i) {
    out[i] = light_face(lighting, face, positions[i], normals[i]);
  }
}

LitColor light_point(const LightingParameters& parameters, Face face, Vec3 eye_position,
                     Vec3 eye_normal) {
  return light_face(prepare_lighting(parameters), face, eye_position, eye_normal);
}

}  // namespace candela::shade
