#include "pipeline/clip.hpp"

#include "core/mat.hpp"

namespace candela::pipeline {

ClipSpaceVertex lerp_vertex(const ClipSpaceVertex& a, const ClipSpaceVertex& b, float t) {
  ClipSpaceVertex r;
  r.position = lerp(a.position, b.position, t);
  r.eye = lerp(a.eye, b.eye, t);
  for (size_t i = 0; i < r.varyings.size(); ++i)
    r.varyings[i] = a.varyings[i] + (b.varyings[i] - a.varyings[i]) * t;
  r.edge_flag = a.edge_flag;
  return r;
}

ClipPlanes make_clip_planes(const DrawState& state) {
  ClipPlanes result;
  if (state.clip_plane_enabled == 0) return result;
  const Mat4 inverse_projection = inverse(state.projection);
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (!(state.clip_plane_enabled & (1u << i))) continue;
    const Vec4 eye_plane = state.clip_planes[static_cast<size_t>(i)];
    // Row vector times matrix: component j is dot(plane, column j of P⁻¹).
    Vec4 clip_plane;
    for (int j = 0; j < 4; ++j) clip_plane[j] = dot(eye_plane, inverse_projection.column(j));
    result.planes[static_cast<size_t>(result.count++)] = clip_plane;
  }
  return result;
}

bool triangle_inside(const ClipSpaceVertex& a, const ClipSpaceVertex& b, const ClipSpaceVertex& c,
                     const ClipPlanes& planes) {
  const std::span<const Vec4> extra = planes.span();
  return (raster::clip_outcode(a.position, extra) | raster::clip_outcode(b.position, extra) |
          raster::clip_outcode(c.position, extra)) == 0;
}

bool clip_triangle(const ClipSpaceVertex& a, const ClipSpaceVertex& b, const ClipSpaceVertex& c,
                   const ClipPlanes& planes, ClippedPolygon& output) {
  const std::array<ClipSpaceVertex, 3> triangle{a, b, c};
  const raster::ClipStatus status = raster::clip_polygon_homogeneous(
      std::span<const ClipSpaceVertex>(triangle), planes.span(), output);
  return (status == raster::ClipStatus::kInside || status == raster::ClipStatus::kClipped) &&
         output.size() >= 3;
}

}  // namespace candela::pipeline
