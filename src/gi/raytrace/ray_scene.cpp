#include "gi/raytrace/ray_scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/transform.hpp"

namespace candela::gi {
namespace {

Vec3 safe_normalize(Vec3 v, Vec3 fallback) {
  const float len = length(v);
  if (!(len > 0.0f) || !std::isfinite(len)) return fallback;
  return v / len;
}

}  // namespace

RayScene::RayScene(const World& world, const BvhBuildOptions& options)
    : world_(world), accel_(world.geometry, options) {
  for (const InstanceInput& instance : world.geometry.instances) {
    normal_matrices_.push_back(inverse_transpose(instance.object_to_world));
    world_to_object_.push_back(inverse(instance.object_to_world));
  }
}

SurfacePoint RayScene::surface(const Ray& ray, const Hit& hit) const {
  SurfacePoint s;
  const InstanceInput& instance = world_.geometry.instances[hit.instance];
  const Mat3& normal_matrix = normal_matrices_[hit.instance];
  s.position = ray.origin + ray.direction * hit.t;
  s.object = hit.instance;
  Vec3 geometric{0, 0, 1}, shading{};
  if (instance.kind == GeometryKind::kTriangles) {
    const TriangleGeometry& mesh = world_.geometry.meshes[instance.geometry];
    const geom::Triangle& t = mesh.triangles[hit.primitive];
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    geometric = normal_matrix * cross(b - a, c - a);
    const std::vector<Vec3>& normals = world_.mesh_normals[instance.geometry];
    if (normals.size() == mesh.positions.size()) {
      const float b0 = 1.0f - hit.b1 - hit.b2;
      shading =
          normal_matrix * (normals[t[0]] * b0 + normals[t[1]] * hit.b1 + normals[t[2]] * hit.b2);
    }
  } else {
    const Vec4 sphere = world_.geometry.sphere_sets[instance.geometry].spheres[hit.primitive];
    const Vec3 local = transform_point(world_to_object_[hit.instance], s.position).xyz();
    geometric = normal_matrix * (local - sphere.xyz());
    shading = geometric;
  }
  s.geometric_normal = safe_normalize(geometric, -normalize(ray.direction));
  s.shading_normal = safe_normalize(shading, s.geometric_normal);
  if (dot(s.shading_normal, s.geometric_normal) < 0.0f) s.shading_normal = -s.shading_normal;
  s.front_face = dot(ray.direction, s.geometric_normal) <= 0.0f;
  const WorldObject& object = world_.objects[hit.instance];
  s.material = &world_.materials[object.material];
  s.area_light = object.area_light;
  return s;
}

Vec3 offset_ray_origin(const SurfacePoint& surface, Vec3 direction) {
  const Vec3 p = surface.position;
  const float magnitude = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  const float offset = 4e-5f * magnitude;
  const Vec3 n = surface.geometric_normal;
  return p + (dot(direction, n) >= 0.0f ? n : -n) * offset;
}

}  // namespace candela::gi
