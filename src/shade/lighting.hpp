// The OpenGL 1.x lighting equation: the one implementation that every lit
// vertex (Gouraud, flat), fragment (Phong shading) and ray hit calls.
// OpenGL 2.1 spec §2.14.1 "Lighting", equation (2.1) with separate specular
// colour (GL 1.2 §2.13.1), and §2.14.6 colour clamping:
//
//   c_pri = e_cm + a_cm·a_cs
//         + Σ_i att_i · spot_i · [ a_cm·a_cli + (n ⊙ VP_i) d_cm·d_cli
//                                  + f_i (n ⊙ ĥ_i)^s_rm s_cm·s_cli ]
//
// where x ⊙ y = max(x·y, 0); VP_i the unit vector from the point to light i
// (its direction for a directional light); f_i = 1 if n ⊙ VP_i ≠ 0, else 0;
// ĥ_i = normalise(VP_i + VP_e) with VP_e the unit vector to the eye (local
// viewer) or (0, 0, 1) (infinite viewer); att_i = 1 / (k0 + k1·d + k2·d²) for
// positional lights (d = distance to the light), 1 for directional ones;
// spot_i = (−VP_i ⊙ ŝ_i)^s_rli when −VP_i·ŝ_i ≥ cos(cutoff), 0 when it is
// smaller, 1 when the cutoff is 180. The spot factor applies to directional
// lights too, as the spec writes it and Mesa computes it (constant over the
// object). Alpha is the diffuse material alpha. With separate specular the
// specular sum moves from c_pri to c_sec; otherwise c_sec = (0, 0, 0, 1)
// (secondary alpha is 1; the colour sum of §3.10 ignores it).
// SpecularModel::kReflectionVector replaces (n ⊙ ĥ)^s by (r ⊙ v)^s, r = 2(n·VP)n
// − VP, v = VP_e (Phong 1975) — the same f_i rule.
//
// Consumes: eye-space point and normal (see below), a Material, the prepared
//   lights and light model.
// Produces: primary and secondary RGBA colours, clamped to [0, 1] unless
//   LightModel::clamp_color is false.
//
// Contract:
// - The normal is used AS GIVEN, as the GL equation does: a non-unit normal
//   scales the diffuse and specular terms. GL_NORMALIZE / GL_RESCALE_NORMAL
//   and renormalising interpolated normals are the caller's business.
// - No allocation, no virtual call; each light costs one sqrt for positional
//   lights, one for ĥ and one pow per non-zero specular / spot exponent.
// - Degenerate input never yields NaN from the equation itself: a light at
//   the point or an eye at the point gives zero vectors (no diffuse, no
//   specular); k0 = k1 = k2 = 0 gives a huge finite attenuation. NaN inputs
//   may give NaN sums; the clamp maps NaN to 0.
#pragma once

#include <array>
#include <span>

#include "core/vec.hpp"
#include "shade/light.hpp"
#include "shade/material.hpp"

namespace candela::shade {

struct LitColor {
  Vec4 primary;    // c_pri
  Vec4 secondary;  // c_sec: the specular sum with separate specular, else (0, 0, 0, 1)
};

// Light-only quantities computed once per draw instead of once per point.
struct PreparedLight {
  Vec4 ambient, diffuse, specular;
  Vec3 position;        // positional: the point xyz / w; directional: unit vector to the light
  Vec3 spot_direction;  // unit ŝ
  float spot_exponent = 0.0f;
  float cos_cutoff = -1.0f;  // cos(spot_cutoff); unused unless `spot`
  float constant_attenuation = 1.0f, linear_attenuation = 0.0f, quadratic_attenuation = 0.0f;
  bool positional = false;
  bool spot = false;
  bool attenuated = false;  // coefficients other than (1, 0, 0)
};

// The enabled lights, packed in light order, with the model and materials.
struct PreparedLighting {
  std::array<PreparedLight, kMaxLights> lights{};
  int light_count = 0;
  LightModel model;
  Material front;
  Material back;
};

enum class Face { kFront, kBack };

// Packs the enabled lights of `parameters` and derives their per-draw values.
PreparedLighting prepare_lighting(const LightingParameters& parameters);

// The equation for one point with the given material and normal, exactly as
// written above (no face selection: pass the back material and −n yourself,
// or use light_face).
LitColor evaluate_lighting(const PreparedLighting& lighting, const Material& material,
                           Vec3 eye_position, Vec3 eye_normal);

// The colour of `face` at a point: with two-sided lighting a back face uses
// the back material and −n (§2.14.1 "two-sided lighting"); without it both
// faces get the front colour, lit with n.
LitColor light_face(const PreparedLighting& lighting, Face face, Vec3 eye_position,
                    Vec3 eye_normal);

// light_face for a batch: out[i] = light_face(lighting, face, positions[i],
// normals[i]). The three spans must have the same size (otherwise only the
// common prefix is lit).
void light_vertices(const PreparedLighting& lighting, Face face, std::span<const Vec3> positions,
                    std::span<const Vec3> normals, std::span<LitColor> out);

// prepare_lighting + light_face, for one-off calls (tests, a ray tracer hit
// when the lights change per call). Prefer preparing once per draw.
LitColor light_point(const LightingParameters& parameters, Face face, Vec3 eye_position,
                     Vec3 eye_normal);

}  // namespace candela::shade
