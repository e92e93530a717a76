#include "gi/raytrace/accel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/thread_pool.hpp"
#include "core/transform.hpp"
#include "gi/raytrace/intersect.hpp"
#include "gi/raytrace/wide_bvh8_avx2.hpp"

namespace candela::gi {
namespace {

bool is_usable_triangle(Vec3 a, Vec3 b, Vec3 c) {
  if (!is_finite(a) || !is_finite(b) || !is_finite(c)) return false;
  const Vec3 n = cross(b - a, c - a);
  return n.x != 0.0f || n.y != 0.0f || n.z != 0.0f;
}

// Leaf `first_slot`..+count of the binary tree's primitive order, packed
// into groups[first_group..] four triangles at a time.
struct LeafGroups {
  uint32_t first_slot, count, first_group;
};

void fill_leaf_groups(const TriangleGeometry& mesh, const Bvh& binary, const LeafGroups& leaf,
                      TriangleGroup* groups) {
  for (uint32_t start = 0; start < leaf.count; start += 4) {
    TriangleGroup& group = groups[leaf.first_group + start / 4];
    for (uint32_t k = 0; k < 4; ++k) {
      // Unused lanes repeat the group's first triangle, marked unused.
      const bool used = start + k < leaf.count;
      const uint32_t index = binary.primitive_order[leaf.first_slot + (used ? start + k : start)];
      const geom::Triangle& t = mesh.triangles[index];
      for (int axis = 0; axis < 3; ++axis) {
        group.a[axis][k] = mesh.positions[t[0]][axis];
        group.b[axis][k] = mesh.positions[t[1]][axis];
        group.c[axis][k] = mesh.positions[t[2]][axis];
      }
      group.primitive[k] = used ? index : kNoPrimitive;
    }
  }
}

// Each leaf lane's slots [child, child + count) of the binary tree's
// primitive order become groups of four triangles, laid out in node
// order (so the same for any thread count); the gathering of the
// vertices, random accesses into the mesh, runs on `threads`.
template <class Tree>
void pack_leaf_groups(const TriangleGeometry& mesh, const Bvh& binary, Tree& tree,
                      std::vector<TriangleGroup>& groups, int threads) {
  constexpr int kWidth = static_cast<int>(sizeof(tree.nodes[0].child) / sizeof(uint32_t));
  std::vector<LeafGroups> leaves;
  uint32_t group_count = 0;
  for (auto& node : tree.nodes)
    for (int lane = 0; lane < kWidth; ++lane) {
      if (node.child[lane] == kEmptyChild || node.count[lane] == 0) continue;
      leaves.push_back({node.child[lane], node.count[lane], group_count});
      node.child[lane] = group_count;
      node.count[lane] = (node.count[lane] + 3) / 4;
      group_count += node.count[lane];
    }
  groups.resize(group_count);
  constexpr size_t kChunk = 1024;  // leaves per work item
  const int64_t chunks = static_cast<int64_t>((leaves.size() + kChunk - 1) / kChunk);
  const auto fill_chunk = [&](int64_t c) {
    const size_t begin = static_cast<size_t>(c) * kChunk;
    const size_t end = std::min(leaves.size(), begin + kChunk);
    for (size_t i = begin; i < end; ++i) fill_leaf_groups(mesh, binary, leaves[i], groups.data());
  };
  if (threads > 1 && chunks > 1) {
    ThreadPool pool(std::min(threads, 256));
    pool.parallel_for(chunks, fill_chunk);
  } else {
    for (int64_t c = 0; c < chunks; ++c) fill_chunk(c);
  }
}

MeshBlas build_mesh_blas(const TriangleGeometry& mesh, const BvhBuildOptions& options, bool wide8) {
  std::vector<Aabb> boxes(mesh.triangles.size());
  const size_t vertex_count = mesh.positions.size();
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const geom::Triangle& t = mesh.triangles[i];
    if (t[0] >= vertex_count || t[1] >= vertex_count || t[2] >= vertex_count) continue;
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    if (!is_usable_triangle(a, b, c)) continue;  // its box stays empty: left out
    boxes[i].extend(a), boxes[i].extend(b), boxes[i].extend(c);
  }
  MeshBlas blas;
  // The SAH counts triangle groups, the unit the traversal tests: leaves
  // come out fuller (less padding) and the tree shallower.
  BvhBuildOptions mesh_options = options;
  mesh_options.cost_block = kTriangleGroupWidth;
  const Bvh binary = build_bvh(boxes, mesh_options);
  for (uint32_t index : binary.primitive_order) blas.bounds.extend(boxes[index]);
  if (wide8) {
    blas.bvh8 = collapse_to_wide8(binary);
    pack_leaf_groups(mesh, binary, blas.bvh8, blas.groups, options.threads);
  } else {
    blas.bvh = collapse_to_wide(binary);
    pack_leaf_groups(mesh, binary, blas.bvh, blas.groups, options.threads);
  }
  blas.triangle_count = binary.primitive_order.size();
  return blas;
}

SphereBlas build_sphere_blas(const SphereGeometry& set, const BvhBuildOptions& options) {
  std::vector<Aabb> boxes(set.spheres.size());
  for (size_t i = 0; i < set.spheres.size(); ++i) {
    const Vec4 s = set.spheres[i];
    if (!(s.w > 0.0f) || !is_finite(s.xyz()) || !std::isfinite(s.w)) continue;
    boxes[i].extend(s.xyz() - Vec3{s.w, s.w, s.w});
    boxes[i].extend(s.xyz() + Vec3{s.w, s.w, s.w});
  }
  SphereBlas blas;
  blas.bvh = build_bvh(boxes, options);
  for (uint32_t index : blas.bvh.primitive_order) {
    blas.spheres.push_back(set.spheres[index]);
    blas.primitives.push_back(index);
    blas.bounds.extend(boxes[index]);
  }
  return blas;
}

Aabb transformed_box(const Aabb& box, const Mat4& m) {
  Aabb out;
  if (box.empty()) return out;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                 corner & 4 ? box.max.z : box.min.z};
    out.extend(transform_point(m, p).xyz());
  }
  return out;
}

bool is_finite_matrix(const Mat4& m) {
  for (float e : m.elements)
    if (!std::isfinite(e)) return false;
  return true;
}

}  // namespace

Accel::Accel(const AccelInput& input, const BvhBuildOptions& options, AccelSimd simd) {
  const auto started = std::chrono::steady_clock::now();
  wide8_ = simd != AccelSimd::kSse && cpu_has_avx2_fma();
  for (const TriangleGeometry& mesh : input.meshes)
    meshes_.push_back(build_mesh_blas(mesh, options, wide8_));
  for (const SphereGeometry& set : input.sphere_sets)
    sphere_sets_.push_back(build_sphere_blas(set, options));
  std::vector<Aabb> boxes;
  for (size_t i = 0; i < input.instances.size(); ++i) {
    const InstanceInput& in = input.instances[i];
    const bool triangles = in.kind == GeometryKind::kTriangles;
    if (in.geometry >= (triangles ? meshes_.size() : sphere_sets_.size())) continue;
    bool invertible = false;
    const Mat4 inverse_matrix = inverse(in.object_to_world, &invertible);
    if (!invertible || !is_finite_matrix(in.object_to_world) || !is_finite_matrix(inverse_matrix))
      continue;
    const Aabb& local = triangles ? meshes_[in.geometry].bounds : sphere_sets_[in.geometry].bounds;
    instances_.push_back({in.kind, in.geometry, static_cast<uint32_t>(i),
                          in.object_to_world == Mat4::identity(), inverse_matrix});
    boxes.push_back(transformed_box(local, in.object_to_world));
  }
  top_ = build_bvh(boxes, options);
  stats_.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stats_.memory_bytes = top_.memory_bytes() + instances_.size() * sizeof(Instance);
  stats_.nodes = top_.nodes.size();
  for (const MeshBlas& m : meshes_) {
    stats_.memory_bytes +=
        m.bvh.memory_bytes() + m.bvh8.memory_bytes() + m.groups.size() * sizeof(TriangleGroup);
    stats_.nodes += m.bvh.nodes.size() + m.bvh8.nodes.size();
    stats_.triangles += m.triangle_count;
  }
  for (const SphereBlas& s : sphere_sets_) {
    stats_.memory_bytes +=
        s.bvh.nodes.size() * sizeof(BvhNode) + s.spheres.size() * (sizeof(Vec4) + sizeof(uint32_t));
    stats_.nodes += s.bvh.nodes.size();
    stats_.spheres += s.spheres.size();
  }
  stats_.instances = instances_.size();
  stats_.node_width = wide8_ ? 8 : 4;
}

Aabb Accel::bounds() const {
  Aabb box;
  if (!top_.nodes.empty())
    for (int axis = 0; axis < 3; ++axis)
      box.min[axis] = top_.nodes[0].min[axis], box.max[axis] = top_.nodes[0].max[axis];
  return box;
}

template <bool kAnyHit>
bool Accel::trace_instance(const Instance& instance, const Ray& ray, Hit& hit) const {
  Vec3 origin = ray.origin, direction = ray.direction;
  if (!instance.identity) {
    origin = transform_point(instance.world_to_object, origin).xyz();
    direction = transform_vector(instance.world_to_object, direction);
  }
  const RayBoxSetup box_setup = setup_ray_box(origin, direction);
  float t_max = hit.t;
  bool found = false;
  if (instance.kind == GeometryKind::kTriangles) {
    const MeshBlas& blas = meshes_[instance.geometry];
    if (wide8_) {
      MeshHit mesh_hit;
      mesh_hit.t = hit.t;
      if (!intersect_mesh_wide8(blas.bvh8, blas.groups, origin, direction, ray.t_min, kAnyHit,
                                mesh_hit))
        return false;
      hit.t = mesh_hit.t, hit.b1 = mesh_hit.b1, hit.b2 = mesh_hit.b2;
      hit.primitive = mesh_hit.primitive;
      hit.instance = instance.input_index;
      return true;
    }
    const RayTriangleSetup triangle_setup = setup_ray_triangle(direction);
    traverse_wide_bvh(blas.bvh, box_setup, ray.t_min, t_max, [&](uint32_t slot, float& t) {
      const TriangleGroup& group = blas.groups[slot];
      float b1 = 0.0f, b2 = 0.0f;
      const int lane =
          intersect_triangle_group(triangle_setup, origin, ray.t_min, group, t, b1, b2);
      if (lane < 0) return false;
      found = true;
      hit.t = t, hit.b1 = b1, hit.b2 = b2;
      hit.primitive = group.primitive[lane];
      hit.instance = instance.input_index;
      return kAnyHit;
    });
  } else {
    const SphereBlas& blas = sphere_sets_[instance.geometry];
    traverse_bvh(blas.bvh, box_setup, ray.t_min, t_max, [&](uint32_t slot, float& t) {
      const Vec4 s = blas.spheres[slot];
      if (!intersect_sphere(origin, direction, ray.t_min, s.xyz(), s.w, t)) return false;
      found = true;
      hit.t = t, hit.b1 = hit.b2 = 0.0f;
      hit.primitive = blas.primitives[slot];
      hit.instance = instance.input_index;
      return kAnyHit;
    });
  }
  return found;
}

template <bool kAnyHit>
bool Accel::trace(const Ray& ray, Hit& hit) const {
  if (!is_valid_ray(ray) || !(ray.t_min < ray.t_max)) return false;
  hit = Hit{};
  hit.t = ray.t_max;
  // A single instance with no transform: straight to its BVH.
  if (instances_.size() == 1) return trace_instance<kAnyHit>(instances_[0], ray, hit);
  const RayBoxSetup setup = setup_ray_box(ray.origin, ray.direction);
  float t_max = ray.t_max;
  bool found = false;
  traverse_bvh(top_, setup, ray.t_min, t_max, [&](uint32_t slot, float& t) {
    if (!trace_instance<kAnyHit>(instances_[top_.primitive_order[slot]], ray, hit)) return false;
    found = true;
    t = hit.t;
    return kAnyHit;
  });
  return found;
}

bool Accel::intersect(const Ray& ray, Hit& hit) const {
  const bool found = trace<false>(ray, hit);
  if (!found) hit = Hit{};
  return found;
}

bool Accel::occluded(const Ray& ray) const {
  Hit hit;
  return trace<true>(ray, hit);
}

}  // namespace candela::gi
