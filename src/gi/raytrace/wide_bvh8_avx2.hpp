// The AVX2 traversal of an 8-wide BVH (wide_bvh.hpp) over a mesh's
// triangle groups (intersect.hpp): the eight child boxes of a node against
// one ray in one 256-bit slab test (fused multiply-subtract per plane, as
// Embree's BVH8 single-ray kernel), hit children visited nearest first, the
// leaves' triangles four at a time by the same watertight test as the SSE
// path (intersect_triangle_group, Woop, Benthin & Wald, JCGT 2013).
//
// Consumes: a WideBvh8 whose leaf lanes index `groups` (child = the first
//   group, count = how many), a ray in the mesh's object space.
// Produces: the nearest hit in (t_min, hit.t), or any hit when asked.
//
// Why a separate file: it is the only code compiled for AVX2 + FMA, chosen
// at run time (cpu_has_avx2_fma) so that the library still runs on
// baseline x86-64 (SSE2), where the 4-wide tree is traversed instead. The
// AVX2 code is confined to functions with a target attribute (not a
// -mavx2 translation unit), so no inline function of a shared header is
// ever emitted in AVX2 for the linker to pick on a machine without it.
// The file is compiled with -ffp-contract=off: the triangle test must round
// exactly as the SSE path does (watertightness rests on that).
#pragma once

#include <cstdint>
#include <span>

#include "core/vec.hpp"
#include "gi/raytrace/intersect.hpp"
#include "gi/raytrace/wide_bvh.hpp"

namespace candela::gi {

// Whether this CPU (and the compiler) can run the AVX2 + FMA traversal.
bool cpu_has_avx2_fma();

struct MeshHit {
  float t = kInfinity;  // in: the farthest distance accepted; out: the hit's
  float b1 = 0.0f, b2 = 0.0f;
  uint32_t primitive = kNoPrimitive;
};

// The nearest triangle hit in (t_min, hit.t) — with `any_hit`, the first
// found — into `hit`; returns whether there was one. Call only when
// cpu_has_avx2_fma().
bool intersect_mesh_wide8(const WideBvh8& bvh, std::span<const TriangleGroup> groups, Vec3 origin,
                          Vec3 direction, float t_min, bool any_hit, MeshHit& hit);

}  // namespace candela::gi
