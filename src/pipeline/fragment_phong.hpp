// Per-fragment Phong shading (Candela's GL_WIN_phong_shading, docs/extensions.md):
// its set-up (stage 5) and its span routine (stage 8).
//
// Consumes: for each filled triangle of a lit draw under ShadeModel::kPhong,
//   the window positions and 1/w of its vertices (setup.hpp) and their Phong
//   varyings (vertex.hpp PhongVertex: eye position, eye normal, current
//   colour); per draw, the prepared lights and colour material.
// Produces: PhongTriangle (planes of varying/w over pixel centres, and the
//   facing that picks the material) and, per covered span, the colour of
//   each fragment lit by the one lighting equation, shade::evaluate_lighting
//   (spec §2.14.1), written with the draw's per-fragment operations.
//
// Per fragment: the varyings are interpolated perspective-correctly (the
// plane of v/w divided by the plane of 1/w, §3.5.1, as the colours of
// Gouraud shading are), the normal is renormalised (interpolation shortens
// it), and for a back-facing polygon under two-sided lighting the back
// material and −n are used (§2.14.1). With GL_COLOR_MATERIAL the interpolated
// current colour replaces the tracked material terms. The lit colour then
// goes through the same clamps as a lit vertex colour (vertex_stage.cpp):
// [0, 1], or the primary + secondary sum clamped to [0, 2] with separate
// specular. One routine per depth function (and with or without colour
// material) is chosen once per draw: no state branch per pixel.
//
// Source: Phong, "Illumination for computer generated pictures", CACM 18(6),
// 1975 (interpolate normals, light per pixel); the lighting itself is GL's.
#pragma once

#include <array>
#include <cstdint>

#include "pipeline/draw_state.hpp"
#include "pipeline/fragment.hpp"
#include "pipeline/fragment_depth.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/vertex.hpp"
#include "shade/lighting.hpp"

namespace candela::pipeline {

// The Phong varyings of a vertex that clipping made from triangle (a, b, c)
// (clip coordinates `triangle`, Phong varyings `varyings`): the clipper
// places every new vertex at an affine combination Σ λ_i P_i of the
// triangle's clip positions and gives it Σ λ_i of every varying
// (lerp_vertex); λ is recovered from `position` (least squares in double,
// exact up to rounding) and applied to the Phong varyings. This keeps the
// Phong varyings out of ClipSpaceVertex (vertex.hpp). A triangle degenerate
// in clip space (no pixels) gets the first vertex's varyings.
PhongVertex phong_varyings_at(Vec4 position, const std::array<Vec4, 3>& triangle,
                              const std::array<const PhongVertex*, 3>& varyings);

// What a draw's Phong triangles share (one per draw in the scene).
struct PhongLighting {
  shade::PreparedLighting prepared;
  ColorMaterial color_material;
  bool color_material_enabled = false;  // some term tracks the colour
};

PhongLighting make_phong_lighting(const VertexLighting& lighting);

struct PhongTriangle {
  std::array<Plane, kPhongVaryingCount> over_w{};  // plane of each varying / w
  bool back_material = false;  // back-facing under two-sided lighting: back material, −n
  uint32_t lighting = 0;       // the draw's PhongLighting in the scene
};

// The planes through the three window positions (the unsnapped ones, as the
// colour planes of setup_window_triangle).
PhongTriangle setup_phong_triangle(const std::array<const WindowVertex*, 3>& window,
                                   const std::array<const PhongVertex*, 3>& varyings,
                                   bool back_material);

// The span routine for the draw's depth function.
// `general`: the draw takes the general route of fragment_ops.hpp.
PhongSpanFunction choose_phong_span(DepthKey key, bool general);

// The colour one fragment gets, exactly as the span routine computes it from
// the interpolated (not yet renormalised) varyings: for tests and tracing.
// `secondary` (separate specular, textured draws): the secondary colour is
// stored there and left out of the result, for the colour sum after
// texturing (§3.9).
Vec4 shade_phong_fragment(const PhongLighting& lighting, bool back_material, Vec3 eye_position,
                          Vec3 eye_normal, Vec4 color, Vec4* secondary = nullptr);

}  // namespace candela::pipeline
