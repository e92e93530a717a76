#include "pipeline/primitive_capture.hpp"

#include <array>
#include <vector>

#include "pipeline/assemble.hpp"
#include "pipeline/clip.hpp"
#include "pipeline/cull.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/vertex_stage.hpp"

namespace candela::pipeline {
namespace {

// Mesa's clipper visits the planes right, left, top, bottom, far, near, then
// the user planes (gallium's clip mask order); as indices of raster/clip3d
// (0 w > 0, 1 x ≥ −w, 2 x ≤ w, 3 y ≥ −w, 4 y ≤ w, 5 z ≥ −w, 6 z ≤ w).
// Plane 0 only trims the degenerate tip at w ≈ 0 and goes first, as there.
constexpr std::array<int, raster::kViewVolumePlanes> kMesaPlaneOrder{0, 2, 1, 4, 3, 6, 5};

struct CaptureContext {
  const DrawState& state;
  WindowTransform window;
  ClipPlanes planes;
  float height = 0;  // the framebuffer's, for Mesa's y (see to_captured)
  bool two_sided = false;
  PrimitiveSink& sink;
};

Vec4 varying4(const ClipSpaceVertex& v, int first) {
  const auto i = static_cast<size_t>(first);
  return {v.varyings[i], v.varyings[i + 1], v.varyings[i + 2], v.varyings[i + 3]};
}

// Window coordinates as Mesa's feedback reads them: its draw module works
// in rows from the top (the line set-up's space, setup.hpp), and feedback
// flips y back, H − y', so y is computed exactly as Mesa's is.
CapturedVertex to_captured(const CaptureContext& capture, const ClipSpaceVertex& v, bool back) {
  const WindowVertex w = to_window(capture.window, v);
  CapturedVertex out;
  out.window = {w.x, capture.height - w.line_y, w.z, 1.0f / w.inverse_w};
  out.color = varying4(v, back ? kVaryingBackColor : kVaryingColor);
  out.texcoord = varying4(v, kVaryingTexcoord0);
  return out;
}

// One Sutherland–Hodgman step as Mesa walks it: from p[0] round to p[0],
// each inside vertex before the crossing that follows it, so the output
// starts at p[0] when p[0] is inside. Crossings are interpolated from the
// inside vertex and snapped (clip.hpp); edge flags as clip.hpp's.
bool clip_step(const ClippedPolygon& input, int plane, std::span<const Vec4> extra,
               ClippedPolygon& output) {
  output.clear();
  const size_t n = input.size();
  const bool user_plane = plane >= raster::kViewVolumePlanes;
  double previous_value = raster::clip_plane_value(plane, input[0].position, extra);
  for (size_t i = 1; i <= n; ++i) {
    const ClipSpaceVertex& previous = input[i - 1];
    const ClipSpaceVertex& current = input[i % n];
    const double current_value = raster::clip_plane_value(plane, current.position, extra);
    const bool previous_in = previous_value >= 0, current_in = current_value >= 0;
    if (previous_in && !output.push_back(previous)) return false;
    if (previous_in != current_in) {
      const ClipSpaceVertex& in = current_in ? current : previous;
      const ClipSpaceVertex& out = current_in ? previous : current;
      const double in_value = current_in ? current_value : previous_value;
      const double out_value = current_in ? previous_value : current_value;
      ClipSpaceVertex crossing =
          lerp_vertex(in, out, static_cast<float>(in_value / (in_value - out_value)));
      raster::snap_to_plane(plane, crossing.position);
      crossing.edge_flag = current_in ? previous.edge_flag : user_plane;
      if (!output.push_back(crossing)) return false;
    }
    previous_value = current_value;
  }
  return true;
}

// The clipped polygon of `triangle` in Mesa's plane order; false when
// nothing is left. `clipped` is false when no plane cut it.
bool clip_in_mesa_order(const std::array<ClipSpaceVertex, 3>& triangle, const ClipPlanes& planes,
                        ClippedPolygon& output, bool& clipped) {
  const std::span<const Vec4> extra = planes.span();
  uint32_t all_out = ~0u, any_out = 0;
  for (const ClipSpaceVertex& v : triangle) {
    const uint32_t code = raster::clip_outcode(v.position, extra);
    all_out &= code;
    any_out |= code;
  }
  output.clear();
  if ((any_out & raster::kOutcodeNonFinite) || all_out != 0) return false;
  for (const ClipSpaceVertex& v : triangle) output.push_back(v);
  clipped = any_out != 0;
  ClippedPolygon scratch;
  ClippedPolygon* current = &output;
  ClippedPolygon* next = &scratch;
  auto step = [&](int plane) {
    if (current->size() < 3 || !(any_out & (1u << plane))) return true;
    if (!clip_step(*current, plane, extra, *next)) return false;
    std::swap(current, next);
    return true;
  };
  for (int plane : kMesaPlaneOrder)
    if (!step(plane)) return false;
  for (int k = 0; k < planes.count; ++k)
    if (!step(raster::kViewVolumePlanes + k)) return false;
  if (current != &output) {
    output.clear();
    for (const ClipSpaceVertex& v : current->vertices()) output.push_back(v);
  }
  return output.size() >= 3;
}

// One triangle after clipping and culling, in its polygon mode; `edges`
// bit i: edge i → i+1 is a boundary edge. Returns whether a line was given
// (the stipple reset goes to the first).
bool emit_triangle(const CaptureContext& capture, PolygonMode mode,
                   const std::array<CapturedVertex, 3>& v, uint8_t edges, bool stipple_reset) {
  PrimitiveSink& sink = capture.sink;
  if (mode == PolygonMode::kFill) {
    sink.triangle(v[0], v[1], v[2]);
    return false;
  }
  if (mode == PolygonMode::kPoint) {
    for (size_t i = 0; i < 3; ++i)
      if (edges & (1u << i)) sink.point(v[i]);
    return false;
  }
  bool emitted = false;
  for (size_t i : {size_t{2}, size_t{0}, size_t{1}}) {
    if (!(edges & (1u << i))) continue;
    sink.line(v[i], v[(i + 1) % 3], stipple_reset && !emitted);
    emitted = true;
  }
  return emitted;
}

void capture_triangle(const CaptureContext& capture, std::array<ClipSpaceVertex, 3> triangle,
                      uint8_t edges, bool stipple_reset) {
  for (size_t i = 0; i < 3; ++i) triangle[i].edge_flag = (edges >> i) & 1u;
  ClippedPolygon polygon;
  bool clipped = false;
  if (!clip_in_mesa_order(triangle, capture.planes, polygon, clipped)) return;
  std::array<WindowVertex, ClippedPolygon::kCapacity> window;
  for (size_t i = 0; i < polygon.size(); ++i) window[i] = to_window(capture.window, polygon[i]);
  const Facing facing = classify_facing(
      std::span<const WindowVertex>(window.data(), polygon.size()), capture.state.cull);
  if (facing.culled) return;
  const bool back = capture.two_sided && !facing.front;
  const PolygonMode mode =
      facing.front ? capture.state.polygon_mode_front : capture.state.polygon_mode_back;
  auto vertex = [&](size_t i) { return to_captured(capture, polygon[i], back); };
  if (!clipped) {
    emit_triangle(capture, mode, {vertex(0), vertex(1), vertex(2)}, edges, stipple_reset);
    return;
  }
  // The fan (p[i-1], p[i], p[0]): its edge 0 is the polygon's edge i-1 → i,
  // edge 1 closes the polygon on the last triangle, edge 2 opens it on the first.
  const size_t n = polygon.size();
  for (size_t i = 2; i < n; ++i) {
    uint8_t fan_edges = polygon[i - 1].edge_flag ? 1u : 0u;
    if (i == n - 1 && polygon[n - 1].edge_flag) fan_edges |= 2u;
    if (i == 2 && polygon[0].edge_flag) fan_edges |= 4u;
    if (emit_triangle(capture, mode, {vertex(i - 1), vertex(i), vertex(0)}, fan_edges,
                      stipple_reset))
      stipple_reset = false;
  }
}

// (0, a, b) of a GL_POLYGON's fan as (a, b, 0), the edge bits turned with it.
AssembledTriangle provoking_last(const AssembledTriangle& t) {
  AssembledTriangle r = t;
  r.vertices = {t.vertices[1], t.vertices[2], t.vertices[0]};
  const uint8_t e = t.boundary_edges;
  r.boundary_edges = static_cast<uint8_t>(((e >> 1) & 0b011) | ((e & 1u) << 2));
  return r;
}

void capture_triangles(const CaptureContext& capture, Primitive primitive,
                       std::span<const ClipSpaceVertex> vertices) {
  std::vector<AssembledTriangle> triangles;
  assemble_triangles(primitive, vertices, triangles, QuadSplit::kDiagonal13);
  for (AssembledTriangle t : triangles) {
    if (primitive == Primitive::kPolygon) t = provoking_last(t);
    capture_triangle(capture,
                     {vertices[t.vertices[0]], vertices[t.vertices[1]], vertices[t.vertices[2]]},
                     t.boundary_edges, t.restart_stipple);
  }
}

void capture_lines(const CaptureContext& capture, Primitive primitive,
                   std::span<const ClipSpaceVertex> vertices) {
  std::vector<AssembledLine> lines;
  assemble_lines(primitive, static_cast<uint32_t>(vertices.size()), lines);
  for (const AssembledLine& line : lines) {
    const std::optional<std::array<ClipSpaceVertex, 2>> clipped = raster::clip_segment_homogeneous(
        vertices[line.vertices[0]], vertices[line.vertices[1]], capture.planes.span());
    if (!clipped) continue;
    capture.sink.line(to_captured(capture, (*clipped)[0], false),
                      to_captured(capture, (*clipped)[1], false), line.restart_stipple);
  }
}

}  // namespace

void capture_primitives(const DrawState& state, Primitive primitive,
                        std::span<const VertexInput> vertices, int framebuffer_height,
                        PrimitiveSink& sink) {
  if (vertices.empty()) return;
  const VertexTransform transform = make_vertex_transform(state);
  std::vector<ClipSpaceVertex> clip_vertices;
  run_vertex_stage(transform, vertices, clip_vertices);
  CaptureContext capture{state,
                         make_window_transform(state.viewport),
                         make_clip_planes(state),
                         static_cast<float>(framebuffer_height),
                         state.lighting.enabled && state.lighting.prepared.model.two_sided,
                         sink};
  capture.window.line_scale_y = -capture.window.scale_y;
  capture.window.line_offset_y = capture.height - capture.window.offset_y;
  if (is_triangle_primitive(primitive)) {
    capture_triangles(capture, primitive, clip_vertices);
  } else if (is_line_primitive(primitive)) {
    capture_lines(capture, primitive, clip_vertices);
  } else {
    for (const ClipSpaceVertex& v : clip_vertices)
      if (raster::clip_point_homogeneous(v.position, capture.planes.span()))
        sink.point(to_captured(capture, v, false));
  }
}

}  // namespace candela::pipeline
