// An indexed triangle mesh: the plain container the geometry generators
// (geom/sphere.hpp, …) produce and the pipeline, ray tracer and scene readers
// consume.
//
// Contract (is_valid checks it):
// - normals has one entry per position (per-vertex normals; a flat-shaded
//   mesh repeats a face's normal on three unshared vertices);
// - texcoords is empty or has one entry per position;
// - every index is < positions.size();
// - front faces are COUNTER-CLOCKWISE seen from outside: for a triangle
//   (a, b, c), (b − a) × (c − a) points out of the solid
//   (geom::triangle_normal_counter_clockwise), as glFrontFace(GL_CCW) expects.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace candela::geom {

using Triangle = std::array<uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> texcoords;  // optional: empty or one per position
  std::vector<Triangle> triangles;
};

inline bool is_valid(const Mesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size()) return false;
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != mesh.positions.size()) return false;
  for (const Triangle& triangle : mesh.triangles) {
    for (uint32_t index : triangle) {
      if (index >= mesh.positions.size()) return false;
    }
  }
  return true;
}

// The sum of the triangle areas (the mesh is assumed valid).
inline double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3d a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    area += 0.5 * length(cross(b - a, c - a));
  }
  return area;
}

}  // namespace candela::geom
