// What the GL front end hands the pipeline per vertex, and what the vertex
// stage hands the rest of the pipeline.
//
// Consumes: nothing (plain data).
// Produces: VertexInput (object-space attributes as the GL "current" values
// were when glVertex / glArrayElement was called) and ClipSpaceVertex (after
// the vertex stage: clip coordinates, eye coordinates for user clip planes,
// and the attributes to interpolate).
#pragma once

#include <array>
#include <cstdint>

#include "core/vec.hpp"

namespace candela::pipeline {

inline constexpr int kMaxTextureUnits = 4;

struct VertexInput {
  Vec4 position{0, 0, 0, 1};  // object coordinates
  Vec4 color{1, 1, 1, 1};     // primary colour, RGBA in [0,1] after GL's normalisation
  Vec3 normal{0, 0, 1};
  std::array<Vec4, kMaxTextureUnits> texcoords{};  // (s, t, r, q); q defaults to 1 in GL
  bool edge_flag = true;                           // glEdgeFlag: edges starting here are boundary
  // glMaterial between glBegin and glEnd: the index of this vertex's
  // materials in VertexLighting::vertex_materials (draw_state.hpp); unused
  // (0) when that list is empty, the common case. It fits in the struct's
  // tail padding, so VertexInput does not grow.
  uint16_t material = 0;
  float fog_coord = 0;  // glFogCoord (GL 1.4), used when GL_FOG_COORD_SRC is GL_FOG_COORD
  // glSecondaryColor (GL 1.4 §2.7), R G B as given (clamped by the vertex
  // stage): the colour sum adds it when GL_COLOR_SUM is on and lighting off.
  Vec3 secondary_color{0, 0, 0};
};

// Interpolated attributes, flat for the rasterizer: colour (4), then texture
// coordinates of each unit (4 each). Later stages (fog, secondary colour)
// extend the list.
inline constexpr int kVaryingColor = 0;
inline constexpr int kVaryingTexcoord0 = 4;
// The back-face colour of two-sided lighting (spec §2.14.1), clipped with
// the rest and selected in place of the colour for back-facing polygons.
inline constexpr int kVaryingBackColor = kVaryingTexcoord0 + 4 * kMaxTextureUnits;
// The fog coordinate (spec §3.10): |z_eye| or glFogCoord's value.
inline constexpr int kVaryingFog = kVaryingBackColor + 4;
// The secondary colour of separate specular lighting (§2.14.1, c_sec, R G
// B), front and back, kept apart from the colour in textured draws only,
// where the colour sum (§3.9) comes after texturing; elsewhere it is added
// in the vertex stage and these stay zero.
inline constexpr int kVaryingSecondary = kVaryingFog + 1;
inline constexpr int kVaryingBackSecondary = kVaryingSecondary + 3;
inline constexpr int kVaryingCount = kVaryingBackSecondary + 3;

struct ClipSpaceVertex {
  Vec4 position;  // clip coordinates
  Vec4 eye;       // eye coordinates (user clip planes are tested here, spec §2.12)
  std::array<float, kVaryingCount> varyings{};
  bool edge_flag = true;
};

// The varyings of per-fragment (Phong) shading, GL_WIN_phong_shading with
// GL_LIGHTING: the eye-space position (xyz / w), the eye-space normal (after
// GL_NORMALIZE / GL_RESCALE_NORMAL) and the current colour (for
// GL_COLOR_MATERIAL), lit per fragment (fragment_phong.hpp). Only lit Phong
// draws have them, in an array beside their ClipSpaceVertex array, so every
// other draw's vertices stay as small as they were (the vertex arrays of
// small-triangle draws are memory-bound: 40 more bytes per vertex cost ~6 %).
// Clipping gives them to new vertices by the same interpolation as
// lerp_vertex (fragment_phong.hpp phong_varyings_at).
inline constexpr int kPhongEyePosition = 0;
inline constexpr int kPhongEyeNormal = 3;
inline constexpr int kPhongColor = 6;
inline constexpr int kPhongVaryingCount = 10;
using PhongVertex = std::array<float, kPhongVaryingCount>;

}  // namespace candela::pipeline
