// Small radiosity scenes built in code for the tests: quads as two input
// triangles, a closed box room, a closed sphere seen from inside, and the
// acceleration structure of a triangle list.
#pragma once

#include <vector>

#include "geom/sphere.hpp"
#include "gi/radiosity/mesh.hpp"
#include "gi/raytrace/accel.hpp"

namespace candela::gi::radiosity::testing {

// The parallelogram corner, corner + u, corner + u + v, corner + v; its front
// is where u × v points.
inline void add_quad(std::vector<InputTriangle>& out, Vec3 corner, Vec3 u, Vec3 v,
                     uint32_t material) {
  const Vec3 n = normalize(cross(u, v));
  out.push_back({{corner, corner + u, corner + u + v}, {n, n, n}, material});
  out.push_back({{corner, corner + u + v, corner + v}, {n, n, n}, material});
}

// The inside of the box [0, size]³: six walls facing in. The ceiling (y =
// size) has `ceiling_material`, the rest `wall_material`.
inline std::vector<InputTriangle> closed_box(float size, uint32_t wall_material,
                                             uint32_t ceiling_material) {
  std::vector<InputTriangle> t;
  const float s = size;
  add_quad(t, {0, 0, 0}, {0, 0, s}, {s, 0, 0}, wall_material);     // floor, +y
  add_quad(t, {0, s, 0}, {s, 0, 0}, {0, 0, s}, ceiling_material);  // ceiling, −y
  add_quad(t, {0, 0, 0}, {s, 0, 0}, {0, s, 0}, wall_material);     // z = 0, +z
  add_quad(t, {0, 0, s}, {0, s, 0}, {s, 0, 0}, wall_material);     // z = s, −z
  add_quad(t, {0, 0, 0}, {0, s, 0}, {0, 0, s}, wall_material);     // x = 0, +x
  add_quad(t, {s, 0, 0}, {0, 0, s}, {0, s, 0}, wall_material);     // x = s, −x
  return t;
}

// A unit icosphere (subdivided `level` times) with its faces turned inward.
inline std::vector<InputTriangle> inside_of_sphere(int level, uint32_t material) {
  const geom::Mesh sphere =
      geom::subdivide_sphere(geom::SphereBase::kIcosahedron, level, geom::SphereNormals::kSmooth)
          .value();
  std::vector<InputTriangle> t;
  for (const geom::Triangle& tri : sphere.triangles) {
    const Vec3 a = sphere.positions[tri[0]], b = sphere.positions[tri[1]],
               c = sphere.positions[tri[2]];
    t.push_back({{a, c, b}, {-a, -c, -b}, material});
  }
  return t;
}

inline Accel accel_of(const std::vector<InputTriangle>& triangles) {
  AccelInput input;
  TriangleGeometry geometry;
  for (const InputTriangle& t : triangles) {
    const auto base = static_cast<uint32_t>(geometry.positions.size());
    for (const Vec3& p : t.positions) geometry.positions.push_back(p);
    geometry.triangles.push_back({base, base + 1, base + 2});
  }
  input.meshes.push_back(std::move(geometry));
  input.instances.push_back({});
  return Accel(input);
}

}  // namespace candela::gi::radiosity::testing
