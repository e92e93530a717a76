#include "scene/tessellate.hpp"

#include <cmath>

#include "core/transform.hpp"
#include "geom/normals.hpp"
#include "geom/sphere.hpp"

namespace candela::scene {
namespace {

// Unit t, b with t × b = n (n unit).
void tangent_basis(Vec3 n, Vec3& t, Vec3& b) {
  const Vec3 pick = std::fabs(n.x) < 0.9f ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  t = geom::normalize_or_zero(cross(pick, n));
  b = cross(n, t);
}

// A segments × segments grid over the parallelogram origin + s·u + t·v,
// facing u × v.
void add_grid(geom::Mesh& mesh, Vec3 origin, Vec3 u, Vec3 v, int segments) {
  const Vec3 normal = geom::normalize_or_zero(cross(u, v));
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  const auto row = static_cast<uint32_t>(segments + 1);
  for (int j = 0; j <= segments; ++j)
    for (int i = 0; i <= segments; ++i) {
      const float s = static_cast<float>(i) / static_cast<float>(segments);
      const float t = static_cast<float>(j) / static_cast<float>(segments);
      mesh.positions.push_back(origin + u * s + v * t);
      mesh.normals.push_back(normal);
    }
  for (uint32_t j = 0; j < static_cast<uint32_t>(segments); ++j)
    for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i) {
      const uint32_t a = base + j * row + i;
      mesh.triangles.push_back({a, a + 1, a + row + 1});
      mesh.triangles.push_back({a, a + row + 1, a + row});
    }
}

// A fan around `center` facing `normal` (unit).
void add_disk(geom::Mesh& mesh, Vec3 center, Vec3 normal, float radius, int segments) {
  Vec3 t, b;
  tangent_basis(normal, t, b);
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.push_back(center);
  mesh.normals.push_back(normal);
  for (int i = 0; i < segments; ++i) {
    const float angle = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(segments);
    mesh.positions.push_back(center + (t * std::cos(angle) + b * std::sin(angle)) * radius);
    mesh.normals.push_back(normal);
  }
  const auto n = static_cast<uint32_t>(segments);
  for (uint32_t i = 0; i < n; ++i)
    mesh.triangles.push_back({base, base + 1 + i, base + 1 + (i + 1) % n});
}

geom::Mesh sphere_mesh(const Sphere& sphere) {
  Result<geom::Mesh> unit = geom::subdivide_sphere(
      geom::SphereBase::kIcosahedron, sphere.subdivision, geom::SphereNormals::kSmooth);
  if (!unit) return {};
  geom::Mesh mesh = std::move(unit.value());
  for (Vec3& p : mesh.positions) p = sphere.center + p * sphere.radius;
  return mesh;
}

geom::Mesh box_mesh(const Box& box) {
  geom::Mesh mesh;
  const Vec3 d = box.max - box.min;
  const Vec3 dx{d.x, 0, 0}, dy{0, d.y, 0}, dz{0, 0, d.z};
  const Vec3 lo = box.min;
  add_grid(mesh, {box.max.x, lo.y, lo.z}, dy, dz, box.segments);  // +x
  add_grid(mesh, lo, dz, dy, box.segments);                       // -x
  add_grid(mesh, {lo.x, box.max.y, lo.z}, dz, dx, box.segments);  // +y
  add_grid(mesh, lo, dx, dz, box.segments);                       // -y
  add_grid(mesh, {lo.x, lo.y, box.max.z}, dx, dy, box.segments);  // +z
  add_grid(mesh, lo, dy, dx, box.segments);                       // -z
  return mesh;
}

geom::Mesh plane_mesh(const Plane& plane) {
  geom::Mesh mesh;
  Vec3 t, b;
  tangent_basis(geom::normalize_or_zero(plane.normal), t, b);
  add_grid(mesh, plane.point - (t + b) * (plane.size * 0.5f), t * plane.size, b * plane.size,
           plane.segments);
  return mesh;
}

geom::Mesh cylinder_mesh(const Cylinder& cylinder) {
  geom::Mesh mesh;
  const Vec3 axis = geom::normalize_or_zero(cylinder.top - cylinder.base);
  Vec3 t, b;
  tangent_basis(axis, t, b);
  const auto n = static_cast<uint32_t>(cylinder.segments);
  for (uint32_t i = 0; i < n; ++i) {
    const float angle = 2.0f * kPi * static_cast<float>(i) / static_cast<float>(n);
    const Vec3 direction = t * std::cos(angle) + b * std::sin(angle);
    mesh.positions.push_back(cylinder.base + direction * cylinder.radius);
    mesh.positions.push_back(cylinder.top + direction * cylinder.radius);
    mesh.normals.push_back(direction);
    mesh.normals.push_back(direction);
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t bottom = 2 * i, top = 2 * i + 1;
    const uint32_t next_bottom = 2 * ((i + 1) % n), next_top = next_bottom + 1;
    mesh.triangles.push_back({bottom, next_bottom, next_top});
    mesh.triangles.push_back({bottom, next_top, top});
  }
  if (cylinder.capped) {
    add_disk(mesh, cylinder.top, axis, cylinder.radius, cylinder.segments);
    add_disk(mesh, cylinder.base, -axis, cylinder.radius, cylinder.segments);
  }
  return mesh;
}

struct Tessellate {
  geom::Mesh operator()(const Sphere& s) const { return sphere_mesh(s); }
  geom::Mesh operator()(const Box& b) const { return box_mesh(b); }
  geom::Mesh operator()(const Quad& q) const {
    geom::Mesh mesh;
    add_grid(mesh, q.corner, q.edge_u, q.edge_v, q.segments);
    return mesh;
  }
  geom::Mesh operator()(const Plane& p) const { return plane_mesh(p); }
  geom::Mesh operator()(const Disk& d) const {
    geom::Mesh mesh;
    add_disk(mesh, d.center, geom::normalize_or_zero(d.normal), d.radius, d.segments);
    return mesh;
  }
  geom::Mesh operator()(const Cylinder& c) const { return cylinder_mesh(c); }
  geom::Mesh operator()(const TriangleMesh& m) const { return m.mesh ? *m.mesh : geom::Mesh{}; }
};

}  // namespace

geom::Mesh tessellate(const Shape& shape) {
  return std::visit(Tessellate{}, shape);
}

Bounds transformed_bounds(const geom::Mesh& mesh, const Mat4& transform) {
  Bounds bounds;
  for (Vec3 p : mesh.positions) bounds.add(transform_point(transform, p).xyz());
  return bounds;
}

SceneGeometryStats geometry_stats(const Scene& scene) {
  SceneGeometryStats stats;
  for (const Object& object : scene.objects) {
    const geom::Mesh mesh = tessellate(object.shape);
    stats.triangles += mesh.triangles.size();
    stats.bounds.add(transformed_bounds(mesh, object.transform));
  }
  return stats;
}

}  // namespace candela::scene
