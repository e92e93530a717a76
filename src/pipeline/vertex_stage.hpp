// Stage 1 of the pipeline (pipeline.hpp lists them all): the vertex stage.
//
// Consumes: VertexInput (object coordinates and the current attributes as
//   glVertex saw them) and the draw's matrices.
// Produces: ClipSpaceVertex: clip coordinates (projection × modelview ×
//   object), eye coordinates (modelview × object, kept for user clip planes
//   and, later, lighting and fog) and the varyings the rasterizer
//   interpolates (colour, texture coordinates).
//
// With GL_LIGHTING on, the colour varyings are the lit colour of the eye-space
// vertex (shade/lighting.hpp, the one lighting equation; spec §2.14) — front,
// and back in kVaryingBackColor under two-sided lighting — instead of the
// current colour (which colour material substitutes for material terms).
// Under Phong shading (ShadeModel::kPhong with GL_LIGHTING) each vertex also
// gets a PhongVertex (vertex.hpp: eye position, eye normal, current colour)
// for per-fragment lighting, from run_phong_vertex_stage; its lit colours are
// then computed only when lines, points or polygon outlines of the draw need
// them (they are Gouraud-shaded, docs/extensions.md).
//
// Source: OpenGL 2.1 spec §2.11 (coordinate transformations). Like Mesa's
// fixed-function vertex program, clip coordinates come from the combined
// matrix P·M computed once per draw in float, so positions match llvmpipe's
// to the last bit where Mesa's arithmetic is the same.
#pragma once

#include <span>
#include <vector>

#include "core/mat.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/texture_coordinates.hpp"
#include "pipeline/vertex.hpp"

namespace candela::pipeline {

struct VertexTransform {
  Mat4 modelview = Mat4::identity();
  Mat4 modelview_projection = Mat4::identity();  // projection × modelview
  // Lighting (spec §2.11.3, §2.14): null when GL_LIGHTING is off. Normals go
  // to eye space by the inverse-transpose of the modelview's 3×3, then
  // GL_RESCALE_NORMAL scales them by `rescale` (1 / |third row of M⁻¹|) and
  // GL_NORMALIZE makes them unit.
  const VertexLighting* lighting = nullptr;
  Mat3 normal_matrix = Mat3::identity();
  float rescale = 1.0f;
  // Phong shading (GL_LIGHTING and ShadeModel::kPhong); `vertex_colors`
  // false skips the per-vertex lighting (a draw of filled polygons only).
  bool phong = false;
  bool vertex_colors = true;
  // colour_sum_after_texturing: the secondary colour goes to its own
  // varyings instead of into the colour.
  bool secondary_apart = false;
  // GL_COLOR_SUM with lighting off (GL 1.4 §3.9): the current secondary
  // colour is added to the colour (or kept apart, as above).
  bool color_sum = false;
  bool fog_from_coord = false;  // the fog varying is glFogCoord's value, not |z_eye|
  // GL_NORMALIZE, GL_RESCALE_NORMAL: they apply to the normals of texture
  // coordinate generation too, with or without lighting.
  bool normalize = false, rescale_normal = false;
  // Texture coordinate generation and texture matrices (units.active_units
  // 0: the current coordinates pass unchanged, the common case).
  TextureCoordinateStage textures;
};

// `phong_fills_only`: the draw rasterizes filled polygons only (no lines,
// points or outlines), so Phong shading needs no per-vertex colours.
VertexTransform make_vertex_transform(const DrawState& state, bool phong_fills_only = false);

ClipSpaceVertex transform_vertex(const VertexTransform& transform, const VertexInput& input);

// Transforms every vertex of a draw into `output` (resized; its capacity is
// reused from draw to draw).
void run_vertex_stage(const VertexTransform& transform, std::span<const VertexInput> vertices,
                      std::vector<ClipSpaceVertex>& output);

// Phong shading: the per-fragment lighting varyings of one vertex, and of
// every vertex of a draw (output[i] for vertices[i]; `transform.phong`).
PhongVertex phong_vertex(const VertexTransform& transform, const VertexInput& input);
void run_phong_vertex_stage(const VertexTransform& transform, std::span<const VertexInput> vertices,
                            std::vector<PhongVertex>& output);

}  // namespace candela::pipeline
