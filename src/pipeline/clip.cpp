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

namespace {

// One Sutherland–Hodgman step with edge flags; false on overflow.
bool clip_against_plane_with_edges(const ClippedPolygon& input, int plane,
                                   std::span<const Vec4> extra, ClippedPolygon& output) {
  output.clear();
  const size_t n = input.size();
  if (n == 0) return true;
  const bool user_plane = plane >= raster::kViewVolumePlanes;
  const ClipSpaceVertex* previous = &input[n - 1];
  double previous_value = raster::clip_plane_value(plane, previous->position, extra);
  for (size_t i = 0; i < n; ++i) {
    const ClipSpaceVertex& current = input[i];
    const double current_value = raster::clip_plane_value(plane, current.position, extra);
    const bool current_in = current_value >= 0, previous_in = previous_value >= 0;
    if (current_in != previous_in) {
      const ClipSpaceVertex& in = current_in ? current : *previous;
      const ClipSpaceVertex& out = current_in ? *previous : current;
      const double in_value = current_in ? current_value : previous_value;
      const double out_value = current_in ? previous_value : current_value;
      ClipSpaceVertex crossing =
          lerp_vertex(in, out, static_cast<float>(in_value / (in_value - out_value)));
      raster::snap_to_plane(plane, crossing.position);
      // Leaving: the crossing starts the new edge along the plane. Entering:
      // it starts what is left of the edge previous → current.
      crossing.edge_flag = current_in ? previous->edge_flag : user_plane;
      if (!output.push_back(crossing)) return false;
    }
    if (current_in && !output.push_back(current)) return false;
    previous = &current;
    previous_value = current_value;
  }
  return true;
}

}  // namespace

bool clip_triangle_with_edges(const std::array<ClipSpaceVertex, 3>& triangle,
                              const ClipPlanes& planes, ClippedPolygon& output) {
  output.clear();
  const std::span<const Vec4> extra = planes.span();
  uint32_t all_out = ~0u, any_out = 0;
  for (const ClipSpaceVertex& v : triangle) {
    const uint32_t code = raster::clip_outcode(v.position, extra);
    all_out &= code;
    any_out |= code;
  }
  if ((any_out & raster::kOutcodeNonFinite) || all_out != 0) return false;
  for (const ClipSpaceVertex& v : triangle) output.push_back(v);
  ClippedPolygon scratch;
  ClippedPolygon* current = &output;
  ClippedPolygon* next = &scratch;
  const int plane_count = raster::kViewVolumePlanes + planes.count;
  for (int plane = 0; plane < plane_count && !current->empty(); ++plane) {
    if (!(any_out & (1u << plane))) continue;
    if (!clip_against_plane_with_edges(*current, plane, extra, *next)) return false;
    std::swap(current, next);
  }
  if (current != &output) {
    output.clear();
    for (const ClipSpaceVertex& v : current->vertices()) output.push_back(v);
  }
  return output.size() >= 3;
}

}  // namespace candela::pipeline
