// The two-level acceleration structure: one bottom-level BVH (bvh.hpp) per
// geometry — a triangle mesh or a set of analytic spheres, in object space —
// and a top-level BVH over instances, each a geometry placed by an affine
// transform (instancing: many instances may share one geometry).
//
// Consumes: AccelInput — geometries (positions + index triples, or sphere
//   centres and radii) and instances (geometry index + object-to-world
//   matrix).
// Produces: Accel, answering the nearest hit (intersect) and any hit
//   (occluded) for rays in world space, and its build statistics.
//
// Contract:
// - A hit reports the instance, the primitive index within its geometry
//   (the input order) and, for triangles, the barycentric weights of the
//   second and third vertices; t is in world units along the ray as given.
// - Rays are transformed into object space unnormalised, so t is shared.
// - Degenerate triangles (zero area, NaN or infinite vertices) are never
//   hit; non-finite or zero-direction rays hit nothing; instances whose
//   matrix is singular or not finite are dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/mat.hpp"
#include "core/vec.hpp"
#include "geom/mesh.hpp"
#include "gi/raytrace/bvh.hpp"
#include "gi/raytrace/intersect.hpp"
#include "gi/raytrace/ray.hpp"
#include "gi/raytrace/wide_bvh.hpp"

namespace candela::gi {

struct TriangleGeometry {
  std::vector<Vec3> positions;
  std::vector<geom::Triangle> triangles;
};

struct SphereGeometry {
  std::vector<Vec4> spheres;  // centre xyz, radius w
};

enum class GeometryKind : uint8_t { kTriangles, kSpheres };

struct InstanceInput {
  GeometryKind kind = GeometryKind::kTriangles;
  uint32_t geometry = 0;  // index into AccelInput::meshes or ::sphere_sets
  Mat4 object_to_world = Mat4::identity();
};

struct AccelInput {
  std::vector<TriangleGeometry> meshes;
  std::vector<SphereGeometry> sphere_sets;
  std::vector<InstanceInput> instances;
};

// Which traversal the meshes use: the 8-wide tree in AVX2 + FMA
// (wide_bvh8_avx2.hpp) when the CPU has it, else the 4-wide tree in SSE.
// kSse forces the fallback (tests compare both paths); kAvx2 on a CPU
// without AVX2 still gets the SSE path.
enum class AccelSimd : uint8_t { kAuto, kSse, kAvx2 };

struct AccelStats {
  double build_seconds = 0.0;
  size_t memory_bytes = 0;  // nodes, leaf primitives, instances
  size_t triangles = 0;     // stored (degenerate ones left out)
  size_t spheres = 0;
  size_t nodes = 0;  // all levels
  size_t instances = 0;
  int node_width = 4;  // of the meshes' trees: 4 (SSE) or 8 (AVX2)
};

// The binary BVH is built (its SAH counting groups of four triangles),
// collapsed to the 4-wide (SSE) or 8-wide (AVX2) tree that is traversed —
// only one of `bvh`, `bvh8` is filled — and dropped. Each leaf's triangles
// are packed four to a TriangleGroup (intersect.hpp), and the wide tree's
// leaf lanes index the groups.
struct MeshBlas {
  WideBvh bvh;
  WideBvh8 bvh8;
  std::vector<TriangleGroup> groups;
  size_t triangle_count = 0;
  Aabb bounds;
};

struct SphereBlas {
  Bvh bvh;
  std::vector<Vec4> spheres;
  std::vector<uint32_t> primitives;
  Aabb bounds;
};

struct Instance {
  GeometryKind kind;
  uint32_t geometry;
  uint32_t input_index;  // index in AccelInput::instances
  bool identity;         // skip the ray transform
  Mat4 world_to_object;
};

class Accel {
 public:
  Accel() = default;
  explicit Accel(const AccelInput& input, const BvhBuildOptions& options = {},
                 AccelSimd simd = AccelSimd::kAuto);

  // The nearest hit in (ray.t_min, ray.t_max); false when none.
  bool intersect(const Ray& ray, Hit& hit) const;
  // Whether anything is hit in (ray.t_min, ray.t_max).
  bool occluded(const Ray& ray) const;

  const AccelStats& stats() const { return stats_; }
  Aabb bounds() const;

 private:
  template <bool kAnyHit>
  bool trace(const Ray& ray, Hit& hit) const;
  template <bool kAnyHit>
  bool trace_instance(const Instance& instance, const Ray& ray, Hit& hit) const;

  std::vector<MeshBlas> meshes_;
  std::vector<SphereBlas> sphere_sets_;
  std::vector<Instance> instances_;
  bool wide8_ = false;
  Bvh top_;
  AccelStats stats_;
};

}  // namespace candela::gi
