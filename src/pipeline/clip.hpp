// Stage 3: primitive clipping.
//
// Consumes: assembled primitives as ClipSpaceVertex (clip coordinates with
//   varyings) and the draw's user clip planes (eye space, glClipPlane).
// Produces: the visible part of each primitive as a convex polygon (or a
//   segment, or a kept point) whose vertices satisfy -w <= x, y, z <= w and
//   every enabled user plane, new vertices interpolated in clip space.
//
// Source: OpenGL 2.1 spec §2.12. The spec tests user planes in eye
// coordinates: (p1 p2 p3 p4) · (xe ye ze we) >= 0. Like Mesa, we carry each
// plane to clip space once per draw, p_clip = p_eye · P⁻¹, which keeps the
// same points (clip = P · eye), and clip everything in one space with
// raster/clip3d.hpp.
#pragma once

#include <array>
#include <span>

#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"
#include "raster/clip3d.hpp"

namespace candela::pipeline {

// lerp for raster::ClipVertex: position and varyings linearly in clip space.
// The edge flag is the inside vertex's `a` (clip3d interpolates from inside).
ClipSpaceVertex lerp_vertex(const ClipSpaceVertex& a, const ClipSpaceVertex& b, float t);

struct ClipPlanes {
  std::array<Vec4, kMaxClipPlanes> planes{};  // clip space, enabled ones first
  int count = 0;
  std::span<const Vec4> span() const { return {planes.data(), static_cast<size_t>(count)}; }
};

ClipPlanes make_clip_planes(const DrawState& state);

using ClippedPolygon =
    raster::ClipPolygonBuffer<ClipSpaceVertex, raster::clip_capacity(3, kMaxClipPlanes)>;

// True when the triangle needs no clipping (all vertices inside every plane):
// the common case, which skips copying vertices.
bool triangle_inside(const ClipSpaceVertex& a, const ClipSpaceVertex& b, const ClipSpaceVertex& c,
                     const ClipPlanes& planes);

// Clips triangle (a, b, c) into `output`; false when nothing is left.
// Edge flags are not tracked (filled polygons do not need them).
bool clip_triangle(const ClipSpaceVertex& a, const ClipSpaceVertex& b, const ClipSpaceVertex& c,
                   const ClipPlanes& planes, ClippedPolygon& output);

// The same for polygon mode LINE / POINT, tracking edge flags: on input,
// vertex i's edge_flag says whether the edge from it to the next is a
// boundary edge; on output, the same for the clipped polygon. An edge that
// clipping creates along a user clip plane is a boundary edge, one along the
// view volume is not: Mesa's rule (draw_pipe_clip.c, "copying NVIDIA's
// behaviour"), so outlines show where user planes cut a polygon but not
// where the window does. Same arithmetic as raster/clip3d.hpp.
bool clip_triangle_with_edges(const std::array<ClipSpaceVertex, 3>& triangle,
                              const ClipPlanes& planes, ClippedPolygon& output);

}  // namespace candela::pipeline
