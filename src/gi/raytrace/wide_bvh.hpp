// A 4-wide BVH for traversal, collapsed from the binary BVH of bvh.hpp
// (the build stays the binned SAH; each wide node takes up to four of the
// binary tree's nodes, splitting the child of largest surface area first —
// the collapse of Wald, Benthin & Boulos, "Getting Rid of Packets", IEEE RT
// 2008, and Dammertz et al., "Shallow Bounding Volume Hierarchies for Fast
// SIMD Ray Tracing of Incoherent Rays", EGSR 2008), whose four child boxes
// the ray tests at once in SSE.
//
// Consumes: a Bvh (bvh.hpp) and rays (RayBoxSetup).
// Produces: WideBvh, 128-byte nodes (four boxes in structure-of-arrays
//   order, four child references); the traversal calls back for every leaf
//   slot of the binary BVH's primitive_order, as traverse_bvh does. Also
//   WideBvh8, the same collapse eight wide (traversed in AVX2).
//
// Why: a binary tree visits two nodes per level with a scalar test; four
// boxes per SSE test halve the levels and use all lanes (Embree's BVH4).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "gi/raytrace/bvh.hpp"

namespace candela::gi {

struct alignas(64) WideBvhNode {
  float min_x[4], min_y[4], min_z[4];
  float max_x[4], max_y[4], max_z[4];
  // Interior child: its node index, count 0. Leaf child: the first slot of
  // primitive_order, count > 0. Empty lane: count 0, child kEmptyChild.
  uint32_t child[4];
  uint32_t count[4];
};
static_assert(sizeof(WideBvhNode) == 128);

inline constexpr uint32_t kEmptyChild = 0xffffffffu;

struct WideBvh {
  std::vector<WideBvhNode> nodes;  // 0 is the root
  // The root when the whole tree is one leaf (the root node then holds it
  // in lane 0).
  size_t memory_bytes() const { return nodes.size() * sizeof(WideBvhNode); }
};

WideBvh collapse_to_wide(const Bvh& bvh);

// The same tree eight wide (Embree's BVH8), for the AVX2 traversal of
// wide_bvh8_avx2.hpp: 256-byte nodes, the same lane layout. Shallower than
// the 4-wide tree (about half the levels), so a ray loads fewer nodes.
struct alignas(64) WideBvh8Node {
  float min_x[8], min_y[8], min_z[8];
  float max_x[8], max_y[8], max_z[8];
  uint32_t child[8];  // as WideBvhNode
  uint32_t count[8];
};
static_assert(sizeof(WideBvh8Node) == 256);

struct WideBvh8 {
  std::vector<WideBvh8Node> nodes;  // 0 is the root
  size_t memory_bytes() const { return nodes.size() * sizeof(WideBvh8Node); }
};

WideBvh8 collapse_to_wide8(const Bvh& bvh);

#if defined(__SSE2__)
// The four child boxes against the ray: a 4-bit mask of the lanes hit and
// their entry distances.
inline int ray_wide_node(const RayBoxSetup& s, const WideBvhNode& node, float t_min, float t_max,
                         float distances[4]) {
  constexpr float kGamma3 = 3.0f * 5.9604645e-8f / (1.0f - 3.0f * 5.9604645e-8f);
  const __m128 widen = _mm_set1_ps(1.0f + 2.0f * kGamma3);
  const float* lows[3] = {node.min_x, node.min_y, node.min_z};
  const float* highs[3] = {node.max_x, node.max_y, node.max_z};
  __m128 t_near = _mm_set1_ps(t_min), t_far = _mm_set1_ps(t_max);
  for (int axis = 0; axis < 3; ++axis) {
    const __m128 inverse = _mm_set1_ps(s.inverse[axis]);
    const __m128 scaled = _mm_set1_ps(s.origin_scaled[axis]);
    const bool negative = s.near_index[axis] != 0;
    const __m128 near_planes = _mm_load_ps(negative ? highs[axis] : lows[axis]);
    const __m128 far_planes = _mm_load_ps(negative ? lows[axis] : highs[axis]);
    const __m128 t0 = _mm_sub_ps(_mm_mul_ps(near_planes, inverse), scaled);
    const __m128 t1 = _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(far_planes, inverse), scaled), widen);
    // NaN distances give way to the interval so far (maxps/minps return
    // their second operand for a NaN lane).
    t_near = _mm_max_ps(t0, t_near);
    t_far = _mm_min_ps(t1, t_far);
  }
  _mm_storeu_ps(distances, t_near);
  const __m128i empty = _mm_cmpeq_epi32(
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(node.child)), _mm_set1_epi32(-1));
  const __m128 hit = _mm_andnot_ps(_mm_castsi128_ps(empty), _mm_cmple_ps(t_near, t_far));
  return _mm_movemask_ps(hit);
}
#else
inline int ray_wide_node(const RayBoxSetup& s, const WideBvhNode& node, float t_min, float t_max,
                         float distances[4]) {
  int mask = 0;
  for (int lane = 0; lane < 4; ++lane) {
    if (node.child[lane] == kEmptyChild) continue;
    BvhNode box{};
    box.min[0] = node.min_x[lane], box.min[1] = node.min_y[lane], box.min[2] = node.min_z[lane];
    box.max[0] = node.max_x[lane], box.max[1] = node.max_y[lane], box.max[2] = node.max_z[lane];
    distances[lane] = ray_node_distance(s, box, t_min, t_max);
    if (distances[lane] < kInfinity) mask |= 1 << lane;
  }
  return mask;
}
#endif

// As traverse_bvh (bvh.hpp), over the wide tree: nearer children first.
template <class LeafFunction>
bool traverse_wide_bvh(const WideBvh& bvh, const RayBoxSetup& s, float t_min, float& t_max,
                       LeafFunction&& leaf) {
  if (bvh.nodes.empty()) return false;
  struct Entry {
    uint32_t child, count;
    float distance;
  };
  // Each level pushes at most 3 entries; the collapsed tree is at most
  // 56 levels deep (bvh.cpp), so 3 × 56 + 4 entries suffice.
  constexpr int kStackSize = 176;
  Entry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0, t_min};
  const WideBvhNode* nodes = bvh.nodes.data();
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.distance > t_max) continue;
    if (entry.count > 0) {
      for (uint32_t slot = entry.child; slot < entry.child + entry.count; ++slot)
        if (leaf(slot, t_max)) return true;
      continue;
    }
    const WideBvhNode& node = nodes[entry.child];
    float distances[4];
    int mask = ray_wide_node(s, node, t_min, t_max, distances);
    // Push the hit lanes farthest first, so the nearest is popped next.
    Entry hits[4];
    int hit_count = 0;
    while (mask) {
      const int lane = __builtin_ctz(static_cast<unsigned>(mask));
      mask &= mask - 1;
      Entry e{node.child[lane], node.count[lane], distances[lane]};
      int i = hit_count++;
      while (i > 0 && hits[i - 1].distance < e.distance) hits[i] = hits[i - 1], --i;
      hits[i] = e;
    }
    for (int i = 0; i < hit_count && top < kStackSize; ++i) stack[top++] = hits[i];
  }
  return false;
}

}  // namespace candela::gi
