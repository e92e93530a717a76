#include "gi/raytrace/wide_bvh8_avx2.hpp"

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define CANDELA_HAVE_AVX2_PATH 1
#include <immintrin.h>
#endif

namespace candela::gi {

#if defined(CANDELA_HAVE_AVX2_PATH)

// Only these functions are compiled for AVX2 + FMA; `flatten` inlines the
// (baseline) header functions they call into them.
#define CANDELA_AVX2 __attribute__((target("avx2,fma")))

bool cpu_has_avx2_fma() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

namespace {

// The per-ray constants of the slab test, eight lanes each, and where in a
// node (in floats) each axis's near and far planes are.
struct Ray8 {
  __m256 inverse[3], origin_scaled[3];
  int near_plane[3], far_plane[3];
};

struct Entry {
  uint32_t child, count;
  float distance;
};

// Each level pushes at most 7 entries and the tree is at most 56 levels
// deep (bvh.cpp).
constexpr int kStackSize = 7 * 56 + 8;
constexpr int kMaxOffset = 8;               // floats between one axis's array and the next
constexpr int kMaxPlanes = 3 * kMaxOffset;  // from the min arrays to the max arrays
constexpr int kChildOffset = 6 * kMaxOffset;

CANDELA_AVX2 Ray8 setup_ray8(Vec3 origin, Vec3 direction) {
  Ray8 r;
  for (int axis = 0; axis < 3; ++axis) {
    const float inverse = 1.0f / direction[axis];
    r.inverse[axis] = _mm256_set1_ps(inverse);
    r.origin_scaled[axis] = _mm256_set1_ps(origin[axis] * inverse);
    const bool negative = direction[axis] < 0.0f;
    r.near_plane[axis] = axis * kMaxOffset + (negative ? kMaxPlanes : 0);
    r.far_plane[axis] = axis * kMaxOffset + (negative ? 0 : kMaxPlanes);
  }
  return r;
}

// The eight child boxes against the ray: the mask of lanes entered within
// (t_min, t_max) and their entry distances. The far distance is widened by
// 2γ(3) as in bvh.hpp (Ize 2013). maxps/minps return their second operand
// for a NaN lane, so a NaN slab distance (0 × ∞) leaves the interval as it
// was, as the SSE test does.
CANDELA_AVX2 inline int node_hits(const WideBvh8Node& node, const Ray8& r, __m256 t_min,
                                  __m256 t_max, __m256& t_near) {
  constexpr float kGamma3 = 3.0f * 5.9604645e-8f / (1.0f - 3.0f * 5.9604645e-8f);
  const __m256 widen = _mm256_set1_ps(1.0f + 2.0f * kGamma3);
  const float* planes = node.min_x;
  __m256 near = t_min, far = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const __m256 t0 = _mm256_fmsub_ps(_mm256_load_ps(planes + r.near_plane[axis]), r.inverse[axis],
                                      r.origin_scaled[axis]);
    const __m256 t1 = _mm256_fmsub_ps(_mm256_load_ps(planes + r.far_plane[axis]), r.inverse[axis],
                                      r.origin_scaled[axis]);
    near = _mm256_max_ps(t0, near);
    far = _mm256_min_ps(_mm256_mul_ps(t1, widen), far);
  }
  t_near = near;
  const __m256i empty =
      _mm256_cmpeq_epi32(_mm256_load_si256(reinterpret_cast<const __m256i*>(planes + kChildOffset)),
                         _mm256_set1_epi32(-1));
  const __m256 hit =
      _mm256_andnot_ps(_mm256_castsi256_ps(empty), _mm256_cmp_ps(near, far, _CMP_LE_OQ));
  return _mm256_movemask_ps(hit);
}

// The hit lanes sorted farthest first into `hits`; returns how many.
CANDELA_AVX2 inline int sorted_hits(const WideBvh8Node& node, int mask, __m256 t_near,
                                    Entry hits[8]) {
  alignas(32) float distances[8];
  _mm256_store_ps(distances, t_near);
  int count = 0;
  while (mask) {
    const int lane = __builtin_ctz(static_cast<unsigned>(mask));
    mask &= mask - 1;
    const Entry e{node.child[lane], node.count[lane], distances[lane]};
    int i = count++;
    while (i > 0 && hits[i - 1].distance < e.distance) hits[i] = hits[i - 1], --i;
    hits[i] = e;
  }
  return count;
}

}  // namespace

CANDELA_AVX2 __attribute__((flatten)) bool intersect_mesh_wide8(
    const WideBvh8& bvh, std::span<const TriangleGroup> groups, Vec3 origin, Vec3 direction,
    float t_min, bool any_hit, MeshHit& hit) {
  if (bvh.nodes.empty()) return false;
  const Ray8 r = setup_ray8(origin, direction);
  const RayTriangleSetup triangle_setup = setup_ray_triangle(direction);
  const __m256 t_min8 = _mm256_set1_ps(t_min);
  const WideBvh8Node* nodes = bvh.nodes.data();
  Entry stack[kStackSize];
  int top = 0;
  Entry current{0, 0, t_min};
  // Locals, not `hit`'s members, so that they stay in registers.
  float t = hit.t, b1 = 0.0f, b2 = 0.0f;
  uint32_t primitive = kNoPrimitive;
  for (;;) {
    if (current.count == 0) {
      // Interior: descend into the nearest child entered, the others pushed.
      const WideBvh8Node& node = nodes[current.child];
      __m256 t_near;
      const int mask = node_hits(node, r, t_min8, _mm256_set1_ps(t), t_near);
      if (mask != 0) {
        Entry hits[8];
        const int count = sorted_hits(node, mask, t_near, hits);
        for (int i = 0; i + 1 < count && top < kStackSize; ++i) stack[top++] = hits[i];
        current = hits[count - 1];
        continue;
      }
    } else {
      for (uint32_t g = current.child; g < current.child + current.count; ++g) {
        const TriangleGroup& group = groups[g];
        const int lane = intersect_triangle_group(triangle_setup, origin, t_min, group, t, b1, b2);
        if (lane < 0) continue;
        primitive = group.primitive[lane];
        if (any_hit) break;
      }
      if (any_hit && primitive != kNoPrimitive) break;
    }
    // Pop, skipping entries now beyond the nearest hit.
    bool popped = false;
    while (top > 0 && !popped) {
      current = stack[--top];
      popped = current.distance <= t;
    }
    if (!popped) break;
  }
  if (primitive == kNoPrimitive) return false;
  hit = {t, b1, b2, primitive};
  return true;
}

#else

bool cpu_has_avx2_fma() {
  return false;
}

bool intersect_mesh_wide8(const WideBvh8&, std::span<const TriangleGroup>, Vec3, Vec3, float, bool,
                          MeshHit&) {
  return false;
}

#endif

}  // namespace candela::gi
