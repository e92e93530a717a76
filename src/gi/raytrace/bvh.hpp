// A bounding volume hierarchy over boxes: the binned surface-area-heuristic
// build (Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies", IEEE RT 2007; the SAH of Goldsmith & Salmon 1987 and
// MacDonald & Booth 1990), compact 32-byte nodes in depth-first order, and a
// stack traversal that visits the child on the ray's side of the split first.
//
// Consumes: one box per primitive (any primitive: triangles, spheres,
//   instances), and rays (ray.hpp).
// Produces: the tree and the order of the primitives in its leaves; the
//   traversal calls back for every leaf primitive whose node the ray enters.
//
// Contract:
// - Primitives whose box is empty or not finite are left out of the tree
//   (a degenerate or NaN triangle can never be hit); huge (1e30) boxes are
//   fine: the SAH is evaluated in double.
// - Node 0 is the root. An interior node's first child follows it; its
//   second child is at `offset`. A leaf's primitives are
//   primitive_order[offset, offset + count).
// - The traversal is conservative (the slab test's far distance is widened
//   by 2γ(3), Ize 2013, "Robust BVH Ray Traversal"), so a primitive the ray
//   hits is never culled by its box.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "core/vec.hpp"
#include "gi/raytrace/ray.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace candela::gi {

struct Aabb {
  Vec3 min{kInfinity, kInfinity, kInfinity};
  Vec3 max{-kInfinity, -kInfinity, -kInfinity};

  bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
  void extend(Vec3 p) {
    min = candela::min(min, p);
    max = candela::max(max, p);
  }
  void extend(const Aabb& box) {
    min = candela::min(min, box.min);
    max = candela::max(max, box.max);
  }
  Vec3 center() const { return (min + max) * 0.5f; }
  double surface_area() const;
};

// 32 bytes: two of them per 64-byte cache line.
struct BvhNode {
  float min[3];
  uint32_t offset;  // interior: the second child's index; leaf: the first primitive
  float max[3];
  uint32_t count_axis;  // bits 0–29: primitive count (0: interior); bits 30–31: split axis

  bool is_leaf() const { return (count_axis & 0x3fffffffu) != 0; }
  uint32_t count() const { return count_axis & 0x3fffffffu; }
  int axis() const { return static_cast<int>(count_axis >> 30); }
};
static_assert(sizeof(BvhNode) == 32);

struct BvhBuildOptions {
  int bin_count = 16;
  int max_leaf_size = 4;
  // SAH costs of one node visit and one primitive test.
  float traversal_cost = 2.0f;
  float intersection_cost = 1.0f;
  // Primitives tested together (a leaf's triangles go four to a SIMD test):
  // the SAH charges a leaf of n primitives ceil(n / cost_block) tests.
  int cost_block = 1;
  // Threads for the build (core/thread_pool.hpp): the top of the tree is
  // split on the calling thread, its subtrees are built in parallel and
  // joined in depth-first order, so the tree is the same for any count.
  int threads = 1;
};

struct Bvh {
  std::vector<BvhNode> nodes;
  std::vector<uint32_t> primitive_order;  // leaf slots → primitive index
  size_t memory_bytes() const {
    return nodes.size() * sizeof(BvhNode) + primitive_order.size() * sizeof(uint32_t);
  }
  bool empty() const { return nodes.empty(); }
};

Bvh build_bvh(std::span<const Aabb> boxes, const BvhBuildOptions& options = {});

// The ray's reciprocal direction and signs, computed once per ray. The
// slab distances are (plane − origin)·inverse = plane·inverse − origin·inverse,
// one fused multiply-add per plane.
struct RayBoxSetup {
  float inverse[3];
  float origin_scaled[3];  // origin · inverse
  int near_index[3];       // 0 (min) or 1 (max): the plane the ray enters by
#if defined(__SSE2__)
  // The same, four lanes (x, y, z, unused): lane 3 of `inverse4` is NaN so
  // the node's offset/count word, loaded with its box, never counts.
  __m128 inverse4, origin_scaled4, negative4;
#endif
};

inline RayBoxSetup setup_ray_box(Vec3 origin, Vec3 direction) {
  RayBoxSetup s;
  for (int axis = 0; axis < 3; ++axis) {
    s.inverse[axis] = 1.0f / direction[axis];
    s.origin_scaled[axis] = origin[axis] * s.inverse[axis];
    s.near_index[axis] = direction[axis] < 0.0f ? 1 : 0;
  }
#if defined(__SSE2__)
  s.inverse4 = _mm_setr_ps(s.inverse[0], s.inverse[1], s.inverse[2],
                           std::numeric_limits<float>::quiet_NaN());
  s.origin_scaled4 = _mm_setr_ps(s.origin_scaled[0], s.origin_scaled[1], s.origin_scaled[2], 0.0f);
  s.negative4 =
      _mm_castsi128_ps(_mm_setr_epi32(-s.near_index[0], -s.near_index[1], -s.near_index[2], 0));
#endif
  return s;
}

// The slab test: the distance at which the ray enters the node's box
// within (t_min, t_max), or +∞ when it misses. A NaN slab distance (0 × ∞,
// the origin on a slab plane of an axis the ray is parallel to) leaves the
// interval unchanged, so it never culls.
inline float ray_node_distance(const RayBoxSetup& s, const BvhNode& node, float t_min,
                               float t_max) {
  constexpr float kGamma3 = 3.0f * 5.9604645e-8f / (1.0f - 3.0f * 5.9604645e-8f);
  constexpr float kWiden = 1.0f + 2.0f * kGamma3;
#if defined(__SSE2__)
  // The node's two 16-byte halves: (min, offset) and (max, count).
  const float* words = reinterpret_cast<const float*>(&node);
  // Lane 3 (the offset / count integers) cleared: read as floats they are
  // denormals, whose arithmetic takes a slow microcode path.
  const __m128 xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
  const __m128 low = _mm_and_ps(_mm_loadu_ps(words), xyz);
  const __m128 high = _mm_and_ps(_mm_loadu_ps(words + 4), xyz);
  const __m128 near_planes =
      _mm_or_ps(_mm_and_ps(s.negative4, high), _mm_andnot_ps(s.negative4, low));
  const __m128 far_planes =
      _mm_or_ps(_mm_and_ps(s.negative4, low), _mm_andnot_ps(s.negative4, high));
  // maxps/minps return their second operand when a lane is NaN: NaN slab
  // distances (and lane 3) give way to t_min / t_max.
  __m128 t0 = _mm_sub_ps(_mm_mul_ps(near_planes, s.inverse4), s.origin_scaled4);
  __m128 t1 = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(far_planes, s.inverse4), s.origin_scaled4),
                         _mm_set1_ps(kWiden));
  t0 = _mm_max_ps(t0, _mm_set1_ps(t_min));
  t1 = _mm_min_ps(t1, _mm_set1_ps(t_max));
  t0 = _mm_max_ps(t0, _mm_shuffle_ps(t0, t0, _MM_SHUFFLE(2, 3, 0, 1)));
  t0 = _mm_max_ps(t0, _mm_shuffle_ps(t0, t0, _MM_SHUFFLE(1, 0, 3, 2)));
  t1 = _mm_min_ps(t1, _mm_shuffle_ps(t1, t1, _MM_SHUFFLE(2, 3, 0, 1)));
  t1 = _mm_min_ps(t1, _mm_shuffle_ps(t1, t1, _MM_SHUFFLE(1, 0, 3, 2)));
  const float t_near = _mm_cvtss_f32(t0), t_far = _mm_cvtss_f32(t1);
#else
  const float* planes[2] = {node.min, node.max};
  float t_near = t_min, t_far = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const float t0 = planes[s.near_index[axis]][axis] * s.inverse[axis] - s.origin_scaled[axis];
    const float t1 =
        (planes[1 - s.near_index[axis]][axis] * s.inverse[axis] - s.origin_scaled[axis]) * kWiden;
    t_near = t0 > t_near ? t0 : t_near;
    t_far = t1 < t_far ? t1 : t_far;
  }
#endif
  return t_near <= t_far ? t_near : kInfinity;
}

inline bool ray_enters_node(const RayBoxSetup& s, const BvhNode& node, float t_min, float t_max) {
  return ray_node_distance(s, node, t_min, t_max) < kInfinity;
}

// Visits the leaves the ray enters, nearer child first (by the distance at
// which the ray enters each child's box). `leaf(slot, t_max)` tests
// primitive_order[slot], may lower t_max (a closer hit) and returns true to
// stop the traversal (an any-hit query). Returns whether it stopped.
template <class LeafFunction>
bool traverse_bvh(const Bvh& bvh, const RayBoxSetup& s, float t_min, float& t_max,
                  LeafFunction&& leaf) {
  if (bvh.nodes.empty()) return false;
  constexpr int kStackSize = 64;
  struct Entry {
    uint32_t node;
    float distance;
  };
  Entry stack[kStackSize];
  int top = 0;
  uint32_t index = 0;
  const BvhNode* nodes = bvh.nodes.data();
  if (!ray_enters_node(s, nodes[0], t_min, t_max)) return false;
  for (;;) {
    const BvhNode& node = nodes[index];
    if (node.is_leaf()) {
      const uint32_t end = node.offset + node.count();
      for (uint32_t slot = node.offset; slot < end; ++slot)
        if (leaf(slot, t_max)) return true;
    } else {
      uint32_t first = index + 1, second = node.offset;
      float d_first = ray_node_distance(s, nodes[first], t_min, t_max);
      float d_second = ray_node_distance(s, nodes[second], t_min, t_max);
      if (d_second < d_first) std::swap(first, second), std::swap(d_first, d_second);
      if (d_first < kInfinity) {
        if (d_second < kInfinity && top < kStackSize) stack[top++] = {second, d_second};
        index = first;
        continue;
      }
    }
    // Pop, skipping nodes now farther than the closest hit.
    for (;;) {
      if (top == 0) return false;
      const Entry entry = stack[--top];
      if (entry.distance <= t_max) {
        index = entry.node;
        break;
      }
    }
  }
}

}  // namespace candela::gi
