#include "pipeline/texture_coordinates.hpp"

#include <cmath>

namespace candela::pipeline {
namespace {

bool generates_from_normal(TexGenMode mode) {
  return mode == TexGenMode::kSphereMap || mode == TexGenMode::kNormalMap ||
         mode == TexGenMode::kReflectionMap;
}

float dot4(Vec4 a, Vec4 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

// r = u − 2 n' (n' · u) with u the unit vector from the eye to the vertex.
Vec3 reflection(Vec4 eye, Vec3 n) {
  Vec3 u{eye.x, eye.y, eye.z};
  if (eye.w != 0.0f && eye.w != 1.0f) u = u * (1.0f / eye.w);
  const float len = length(u);
  if (len > 0.0f) u = u * (1.0f / len);
  const float d = 2.0f * (n.x * u.x + n.y * u.y + n.z * u.z);
  return u - n * d;
}

}  // namespace

TextureCoordinateStage make_texture_coordinate_stage(
    const std::array<TextureUnit, kMaxTextureUnits>& units) {
  TextureCoordinateStage stage;
  for (int i = 0; i < kMaxTextureUnits; ++i) {
    const TextureUnit& unit = units[static_cast<size_t>(i)];
    if (!unit.enabled()) continue;
    bool generates = false;
    for (const TexGenCoordinate& g : unit.texgen) {
      generates = generates || g.enabled;
      stage.needs_normal = stage.needs_normal || (g.enabled && generates_from_normal(g.mode));
    }
    if (generates || !unit.matrix_is_identity) stage.active_units |= 1u << i;
  }
  if (stage.active_units != 0) stage.units = &units;
  return stage;
}

Vec4 texture_coordinates(const TextureUnit& unit, Vec4 current, Vec4 object, Vec4 eye,
                         Vec3 eye_normal) {
  Vec4 coords = current;
  bool reflected = false;
  Vec3 r{};
  for (int k = 0; k < 4; ++k) {
    const TexGenCoordinate& g = unit.texgen[static_cast<size_t>(k)];
    if (!g.enabled) continue;
    float value = coords[k];
    switch (g.mode) {
      case TexGenMode::kObjectLinear:
        value = dot4(g.object_plane, object);
        break;
      case TexGenMode::kEyeLinear:
        value = dot4(g.eye_plane, eye);
        break;
      case TexGenMode::kNormalMap:
        if (k < 3) value = eye_normal[k];
        break;
      case TexGenMode::kSphereMap:
      case TexGenMode::kReflectionMap:
        if (!reflected) r = reflection(eye, eye_normal), reflected = true;
        if (g.mode == TexGenMode::kReflectionMap) {
          if (k < 3) value = r[k];
        } else if (k < 2) {
          const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
          value = m > 0.0f ? (k == 0 ? r.x : r.y) / m + 0.5f : 0.5f;
        }
        break;
    }
    coords[k] = value;
  }
  return unit.matrix_is_identity ? coords : unit.matrix * coords;
}

}  // namespace candela::pipeline
