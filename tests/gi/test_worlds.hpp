// Small worlds built in code for the integrator tests: quads as two
// triangles, spheres, materials — in eye space (the camera at the origin
// looking down −z), as world.hpp defines it.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gi/raytrace/bvh.hpp"
#include "gi/raytrace/world.hpp"

namespace candela::gi::testing {

// `count` boxes at random in [−10, 10]³, each edge up to `max_size` long
// (fixed seed: the same boxes every run).
inline std::vector<Aabb> random_boxes(int count, uint32_t seed, float max_size = 1.0f) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> position(-10.0f, 10.0f), size(0.0f, max_size);
  std::vector<Aabb> boxes(static_cast<size_t>(count));
  for (Aabb& box : boxes) {
    const Vec3 p{position(random), position(random), position(random)};
    box.extend(p);
    box.extend(p + Vec3{size(random), size(random), size(random)});
  }
  return boxes;
}

inline uint32_t add_material(World& world, SurfaceMaterial material) {
  world.materials.push_back(material);
  return static_cast<uint32_t>(world.materials.size() - 1);
}

// A material with only an emission (black otherwise): an emitter.
inline SurfaceMaterial emitter(Vec3 emission) {
  SurfaceMaterial m;
  m.phong.ambient = {0, 0, 0, 1};
  m.phong.diffuse = {0, 0, 0, 1};
  m.phong.emission = {emission, 1};
  return m;
}

inline SurfaceMaterial lambert(Vec3 albedo) {
  SurfaceMaterial m;
  m.phong.ambient = {0, 0, 0, 1};
  m.phong.diffuse = {albedo, 1};
  return m;
}

// The parallelogram corner + [0,1]·u + [0,1]·v, front face towards u × v.
inline void add_quad(World& world, Vec3 corner, Vec3 u, Vec3 v, uint32_t material,
                     int area_light = -1) {
  TriangleGeometry mesh;
  mesh.positions = {corner, corner + u, corner + u + v, corner + v};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Vec3 n = normalize(cross(u, v));
  world.mesh_normals.push_back({n, n, n, n});
  world.geometry.instances.push_back({GeometryKind::kTriangles,
                                      static_cast<uint32_t>(world.geometry.meshes.size()),
                                      Mat4::identity()});
  world.geometry.meshes.push_back(std::move(mesh));
  world.objects.push_back({material, area_light});
}

inline void add_sphere(World& world, Vec3 center, float radius, uint32_t material) {
  world.geometry.instances.push_back({GeometryKind::kSpheres,
                                      static_cast<uint32_t>(world.geometry.sphere_sets.size()),
                                      Mat4::identity()});
  world.geometry.sphere_sets.push_back({{Vec4{center, radius}}});
  world.objects.push_back({material, -1});
}

// An area light (and its emitting quad) of radiance `emission`.
inline void add_area_light(World& world, Vec3 corner, Vec3 u, Vec3 v, Vec3 emission) {
  WorldLight light;
  light.kind = LightKind::kArea;
  light.corner = corner, light.edge_u = u, light.edge_v = v;
  light.emission = emission;
  light.gl.position = {corner + (u + v) * 0.5f, 1.0f};
  light.gl.diffuse = {emission, 1};
  light.gl.specular = {0, 0, 0, 1};
  light.gl.enabled = true;
  world.lights.push_back(light);
  add_quad(world, corner, u, v, add_material(world, emitter(emission)),
           static_cast<int>(world.lights.size() - 1));
}

// A closed box of side 2 around (0, 0, −4) seen from the origin through its
// open front (z = −3): red left, green right, white elsewhere, a square
// light under the ceiling, a white block inside. Small Cornell-box analogue.
inline World small_cornell_box(Vec2i size) {
  World world;
  world.camera.size = size;
  world.camera.fov_y = 40.0f;
  world.ambient = {0, 0, 0};
  const uint32_t white = add_material(world, lambert({0.75f, 0.75f, 0.75f}));
  const uint32_t red = add_material(world, lambert({0.7f, 0.1f, 0.1f}));
  const uint32_t green = add_material(world, lambert({0.1f, 0.7f, 0.1f}));
  const float z0 = -5.0f;
  add_quad(world, {-1, -1, z0}, {2, 0, 0}, {0, 0, 2}, white);  // floor, up
  add_quad(world, {-1, 1, z0}, {0, 0, 2}, {2, 0, 0}, white);   // ceiling, down
  add_quad(world, {-1, -1, z0}, {0, 2, 0}, {2, 0, 0}, white);  // back, +z
  add_quad(world, {-1, -1, z0}, {0, 0, 2}, {0, 2, 0}, red);    // left, +x
  add_quad(world, {1, -1, z0}, {0, 2, 0}, {0, 0, 2}, green);   // right, −x
  add_area_light(world, {-0.3f, 0.99f, -4.3f}, {0, 0, 0.6f}, {0.6f, 0, 0}, {12, 12, 12});
  add_sphere(world, {0.35f, -0.6f, -4.2f}, 0.4f, white);
  return world;
}

}  // namespace candela::gi::testing
