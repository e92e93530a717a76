// Texture coordinates per vertex (OpenGL 1.5 spec §2.11.4 and §2.11.2):
// coordinate generation (glTexGen), then the unit's texture matrix.
//
// Consumes: a vertex's current texture coordinates, object and eye
//   position and eye-space normal; the draw's TextureUnits (texture.hpp).
// Produces: (s, t, r, q) per enabled unit, which the rasterizer interpolates
//   (perspective-correct, divided by q per fragment).
//
// Generation, for each of s, t, r, q with GL_TEXTURE_GEN_* on:
// - OBJECT_LINEAR: g = p · (x_o, y_o, z_o, w_o) with the object plane;
// - EYE_LINEAR: g = p' · (x_e, y_e, z_e, w_e) with the eye plane as stored
//   (already times the inverse modelview of its glTexGen call);
// - SPHERE_MAP (s and t only): r = u − 2 n' (n' · u) for u the unit vector
//   from the eye to the vertex and n' the eye normal, m = 2 √(r_x² + r_y² +
//   (r_z + 1)²), s = r_x / m + ½, t = r_y / m + ½;
// - REFLECTION_MAP (1.3): (r_x, r_y, r_z); NORMAL_MAP (1.3): n'.
#pragma once

#include <array>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "pipeline/texture.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

// Per draw: the units whose coordinates need work (generation on, or a
// matrix other than the identity); texture matrices of disabled units are
// not applied (their coordinates are never read).
struct TextureCoordinateStage {
  const std::array<TextureUnit, kMaxTextureUnits>* units = nullptr;
  uint32_t active_units = 0;  // bit i: unit i generates or transforms
  bool needs_normal = false;  // some unit generates from the normal
};

TextureCoordinateStage make_texture_coordinate_stage(
    const std::array<TextureUnit, kMaxTextureUnits>& units);

// The coordinates of one unit.
Vec4 texture_coordinates(const TextureUnit& unit, Vec4 current, Vec4 object, Vec4 eye,
                         Vec3 eye_normal);

}  // namespace candela::pipeline
