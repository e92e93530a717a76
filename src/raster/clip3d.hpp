// Clipping in homogeneous clip coordinates: points, segments and polygons
// against the view volume and extra planes, with vertex attributes.
//
// Consumes: vertices in clip coordinates (after the projection matrix, before
// the perspective divide), with any attributes, and extra planes given as Vec4
// p in clip space, each keeping the points v with dot(p, v) ≥ 0 (a user clip
// plane given in eye space reaches clip space as p_clip = p_eye · P⁻¹).
// Produces: the clipped primitive as vertices inside every plane, new vertices
// interpolated linearly in clip space (attributes included), ready for the
// perspective divide: every output vertex has w ≥ kMinClipW > 0.
//
// Source: OpenGL 2.1 specification §2.12 "Primitive Clipping" (the view volume
// −w ≤ x, y, z ≤ w, user planes, and t-interpolation of attributes);
// Sutherland & Hodgman 1974 for polygons (here in 4-D, as Blinn & Newell,
// "Clipping Using Homogeneous Coordinates", SIGGRAPH 1978); Liang & Barsky 1984
// for segments. Clipping before the divide is what makes vertices behind the
// eye (w ≤ 0) safe: nothing is divided until it is known to be in front.
//
// Vertex type: any V satisfying ClipVertex — a default-constructible value
// with a member `Vec4 position` and a free `V lerp_vertex(const V& a, const V& b,
// float t)` (found by ADL) returning a + t (b − a) for position and attributes.
// AttributeVertex<N> is a ready-made one (position + N floats). The pipeline
// can use its own vertex struct by giving it a lerp_vertex.
//
// Planes, in outcode bit order: 0 w ≥ kMinClipW, 1 x ≥ −w, 2 x ≤ w, 3 y ≥ −w,
// 4 y ≤ w, 5 z ≥ −w, 6 z ≤ w, then extra plane k at bit 7 + k (at most
// kMaxExtraClipPlanes). Plane 0 removes only the degenerate tip of the view
// volume at w ≈ 0 (where |x|, |y|, |z| ≤ w ≈ 0) so the divide is always safe;
// it goes first so that every later interpolation is between vertices with
// w > 0.
//
// Hot path: no heap allocation. Polygons are clipped into a fixed-capacity
// ClipPolygonBuffer on the stack; a convex n-gon clipped by k planes has at
// most n + k vertices (clip_capacity). Only planes that some input vertex
// violates are visited. A new vertex is always interpolated from the inside
// vertex towards the outside one, so triangles sharing an edge get identical
// new vertices (no cracks); on planes 0–6 the
// clipped coordinate is set exactly (x = −w, …), so x/w is exactly ±1 there.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>

#include "core/vec.hpp"

namespace candela::raster {

template <class V>
concept ClipVertex = std::copyable<V> && std::default_initializable<V> &&
    std::same_as<decltype(V::position), Vec4> && requires(const V& a, const V& b, float t) {
  { lerp_vertex(a, b, t) } -> std::same_as<V>;
};

// A vertex with N float attributes (colours, texture coordinates, fog, …).
template <int N>
struct AttributeVertex {
  Vec4 position;
  std::array<float, N> attributes{};
};

template <int N>
AttributeVertex<N> lerp_vertex(const AttributeVertex<N>& a, const AttributeVertex<N>& b, float t) {
  AttributeVertex<N> r;
  r.position = lerp(a.position, b.position, t);
  for (int i = 0; i < N; ++i)
    r.attributes[i] = a.attributes[i] + (b.attributes[i] - a.attributes[i]) * t;
  return r;
}

inline constexpr float kMinClipW = 1e-6f;
inline constexpr int kViewVolumePlanes = 7;  // w ≥ kMinClipW plus the six faces
inline constexpr int kMaxExtraClipPlanes = 24;
inline constexpr uint32_t kOutcodeNonFinite = 1u << 31;  // a coordinate is NaN / ±Inf

// Bit i set when `position` is outside plane i (see the plane order above);
// kOutcodeNonFinite (and nothing else) for non-finite positions. Extra planes
// beyond kMaxExtraClipPlanes are ignored here; the clip functions refuse them.
uint32_t clip_outcode(Vec4 position, std::span<const Vec4> extra_planes = {});

// Signed distance-like value of `position` for plane i: ≥ 0 is inside.
// Computed in double, so finite float input never overflows.
double clip_plane_value(int plane, Vec4 position, std::span<const Vec4> extra_planes);

// Sets the coordinate that plane i constrains exactly onto the plane (planes
// 0–6); extra planes are left as interpolated.
void snap_to_plane(int plane, Vec4& position);

// Point clipping: true iff the position is finite and inside every plane.
inline bool clip_point_homogeneous(Vec4 position, std::span<const Vec4> extra_planes = {}) {
  return extra_planes.size() <= kMaxExtraClipPlanes && clip_outcode(position, extra_planes) == 0;
}

enum class ClipStatus : uint8_t {
  kInside,    // trivially accepted by outcodes: output holds the input unchanged
  kClipped,   // output holds the clipped primitive (some vertices are new)
  kOutside,   // nothing visible: output is empty
  kInvalid,   // non-finite position, too few vertices or too many planes: empty
  kOverflow,  // the output capacity was too small: empty (see clip_capacity)
};

constexpr size_t clip_capacity(size_t input_vertices, size_t extra_planes) {
  return input_vertices + kViewVolumePlanes + extra_planes;
}

// Fixed-capacity vertex list: what the pipeline keeps on the stack per triangle.
template <class V, size_t Capacity>
class ClipPolygonBuffer {
 public:
  static constexpr size_t kCapacity = Capacity;
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }
  const V& operator[](size_t i) const { return items_[i]; }
  std::span<const V> vertices() const { return {items_.data(), size_}; }
  // False (and nothing stored) when full.
  bool push_back(const V& v) {
    if (size_ == Capacity) return false;
    items_[size_++] = v;
    return true;
  }

 private:
  std::array<V, Capacity> items_{};
  size_t size_ = 0;
};

// A triangle clipped by the view volume and up to kExtraPlanes extra planes.
template <class V, size_t kExtraPlanes = 6>
using ClippedTriangle = ClipPolygonBuffer<V, clip_capacity(3, kExtraPlanes)>;

namespace detail {

// One Sutherland–Hodgman stage in 4-D; false on overflow.
template <class V, size_t Capacity>
bool clip_polygon_against_plane(const ClipPolygonBuffer<V, Capacity>& input, int plane,
                                std::span<const Vec4> extra_planes,
                                ClipPolygonBuffer<V, Capacity>& output) {
  output.clear();
  const size_t n = input.size();
  if (n == 0) return true;
  const V* previous = &input[n - 1];
  double previous_value = clip_plane_value(plane, previous->position, extra_planes);
  for (size_t i = 0; i < n; ++i) {
    const V& current = input[i];
    const double current_value = clip_plane_value(plane, current.position, extra_planes);
    const bool current_in = current_value >= 0, previous_in = previous_value >= 0;
    if (current_in != previous_in) {
      const V& in = current_in ? current : *previous;
      const V& out = current_in ? *previous : current;
      const double in_value = current_in ? current_value : previous_value;
      const double out_value = current_in ? previous_value : current_value;
      V crossing = lerp_vertex(in, out, static_cast<float>(in_value / (in_value - out_value)));
      snap_to_plane(plane, crossing.position);
      if (!output.push_back(crossing)) return false;
    }
    if (current_in && !output.push_back(current)) return false;
    previous = &current;
    previous_value = current_value;
  }
  return true;
}

}  // namespace detail

// Sutherland–Hodgman in homogeneous coordinates for a convex polygon (a
// triangle from the pipeline). The result is in `output`.
template <ClipVertex V, size_t Capacity>
ClipStatus clip_polygon_homogeneous(std::span<const V> polygon, std::span<const Vec4> extra_planes,
                                    ClipPolygonBuffer<V, Capacity>& output) {
  output.clear();
  if (polygon.size() < 3 || extra_planes.size() > kMaxExtraClipPlanes) return ClipStatus::kInvalid;
  uint32_t all_out = ~0u, any_out = 0;
  for (const V& v : polygon) {
    const uint32_t code = clip_outcode(v.position, extra_planes);
    all_out &= code;
    any_out |= code;
  }
  if (any_out & kOutcodeNonFinite) return ClipStatus::kInvalid;
  if (all_out != 0) return ClipStatus::kOutside;  // trivial reject: all beyond one plane
  if (polygon.size() > Capacity) return ClipStatus::kOverflow;
  for (const V& v : polygon) output.push_back(v);
  if (any_out == 0) return ClipStatus::kInside;  // trivial accept
  ClipPolygonBuffer<V, Capacity> scratch;
  ClipPolygonBuffer<V, Capacity>* current = &output;
  ClipPolygonBuffer<V, Capacity>* next = &scratch;
  const int plane_count = kViewVolumePlanes + static_cast<int>(extra_planes.size());
  for (int plane = 0; plane < plane_count; ++plane) {
    // Clipped vertices stay in the convex hull of the input, so a plane that
    // no input vertex violates cannot cut the polygon.
    if (!(any_out & (1u << plane))) continue;
    if (!detail::clip_polygon_against_plane(*current, plane, extra_planes, *next)) {
      output.clear();
      return ClipStatus::kOverflow;
    }
    std::swap(current, next);
    if (current->empty()) break;
  }
  if (current != &output) {
    output.clear();
    for (const V& v : current->vertices()) output.push_back(v);
  }
  return output.empty() ? ClipStatus::kOutside : ClipStatus::kClipped;
}

// Segment clipping (Liang–Barsky over all planes): the visible part, or nothing
// (also for non-finite input or too many planes).
template <ClipVertex V>
std::optional<std::array<V, 2>> clip_segment_homogeneous(const V& a, const V& b,
                                                         std::span<const Vec4> extra_planes = {}) {
  if (extra_planes.size() > kMaxExtraClipPlanes) return std::nullopt;
  const uint32_t code_a = clip_outcode(a.position, extra_planes);
  const uint32_t code_b = clip_outcode(b.position, extra_planes);
  if (((code_a | code_b) & kOutcodeNonFinite) || (code_a & code_b)) return std::nullopt;
  if ((code_a | code_b) == 0) return std::array<V, 2>{a, b};
  double t_enter = 0, t_leave = 1;
  int enter_plane = -1, leave_plane = -1;
  const int plane_count = kViewVolumePlanes + static_cast<int>(extra_planes.size());
  for (int plane = 0; plane < plane_count; ++plane) {
    if (!((code_a | code_b) & (1u << plane))) continue;
    const double value_a = clip_plane_value(plane, a.position, extra_planes);
    const double value_b = clip_plane_value(plane, b.position, extra_planes);
    const double t = value_a / (value_a - value_b);  // only one is negative here
    if (value_a < 0 && t > t_enter) t_enter = t, enter_plane = plane;
    if (value_b < 0 && t < t_leave) t_leave = t, leave_plane = plane;
    if (t_enter > t_leave) return std::nullopt;
  }
  std::array<V, 2> result{a, b};
  if (enter_plane >= 0) {
    result[0] = lerp_vertex(a, b, static_cast<float>(t_enter));
    snap_to_plane(enter_plane, result[0].position);
  }
  if (leave_plane >= 0) {
    result[1] = lerp_vertex(a, b, static_cast<float>(t_leave));
    snap_to_plane(leave_plane, result[1].position);
  }
  return result;
}

}  // namespace candela::raster
