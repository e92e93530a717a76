#include "geom/sphere.hpp"

#include <cmath>
#include <string>
#include <unordered_map>

#include "geom/normals.hpp"

namespace candela::geom {
namespace {

// Turns any triangle that is clockwise seen from outside around, so the face
// lists below need not be hand-oriented.
void orient_outward(Mesh& mesh) {
  for (Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    if (dot(cross(b - a, c - a), a + b + c) < 0.0f) std::swap(t[1], t[2]);
  }
}

Mesh make_welded(std::vector<Vec3> corners, std::vector<Triangle> faces) {
  Mesh mesh;
  for (Vec3& corner : corners) corner = normalize(corner);
  mesh.normals = corners;
  mesh.positions = std::move(corners);
  mesh.triangles = std::move(faces);
  orient_outward(mesh);
  return mesh;
}

Mesh tetrahedron() {
  return make_welded({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                     {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
}

Mesh octahedron() {
  // +x, −x, +y, −y, +z, −z; a face per octant.
  return make_welded(
      {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
      {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

Mesh icosahedron() {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;  // the golden ratio
  return make_welded(
      {{-1, t, 0},
       {1, t, 0},
       {-1, -t, 0},
       {1, -t, 0},
       {0, -1, t},
       {0, 1, t},
       {0, -1, -t},
       {0, 1, -t},
       {t, 0, -1},
       {t, 0, 1},
       {-t, 0, -1},
       {-t, 0, 1}},
      {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
       {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}});
}

// The index of the (unit-sphere) midpoint of edge (a, b), created once.
uint32_t midpoint(Mesh& mesh, std::unordered_map<uint64_t, uint32_t>& cache, uint32_t a,
                  uint32_t b) {
  const uint64_t key = a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
  const auto [it, inserted] = cache.try_emplace(key, static_cast<uint32_t>(mesh.positions.size()));
  if (inserted) {
    const Vec3 point = normalize(mesh.positions[a] + mesh.positions[b]);
    mesh.positions.push_back(point);
    mesh.normals.push_back(point);
  }
  return it->second;
}

}  // namespace

Mesh base_polyhedron(SphereBase base) {
  switch (base) {
    case SphereBase::kTetrahedron:
      return tetrahedron();
    case SphereBase::kOctahedron:
      return octahedron();
    case SphereBase::kIcosahedron:
      return icosahedron();
  }
  return icosahedron();
}

Mesh subdivide_once(const Mesh& sphere) {
  Mesh finer;
  finer.positions = sphere.positions;
  finer.normals = sphere.positions;
  finer.triangles.reserve(sphere.triangles.size() * 4);
  std::unordered_map<uint64_t, uint32_t> cache;
  cache.reserve(sphere.triangles.size() * 3 / 2);
  for (const Triangle& t : sphere.triangles) {
    const uint32_t ab = midpoint(finer, cache, t[0], t[1]);
    const uint32_t bc = midpoint(finer, cache, t[1], t[2]);
    const uint32_t ca = midpoint(finer, cache, t[2], t[0]);
    // Angel's divide_triangle order: three corners, then the middle; all
    // keep the parent's counter-clockwise orientation.
    finer.triangles.push_back({t[0], ab, ca});
    finer.triangles.push_back({ab, t[1], bc});
    finer.triangles.push_back({ca, bc, t[2]});
    finer.triangles.push_back({ab, bc, ca});
  }
  return finer;
}

Mesh with_face_normals(const Mesh& mesh) {
  Mesh flat;
  flat.positions.reserve(mesh.triangles.size() * 3);
  flat.normals.reserve(mesh.triangles.size() * 3);
  flat.triangles.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const Vec3 normal = triangle_normal_counter_clockwise(a, b, c);
    const auto first = static_cast<uint32_t>(flat.positions.size());
    for (Vec3 p : {a, b, c}) {
      flat.positions.push_back(p);
      flat.normals.push_back(normal);
    }
    flat.triangles.push_back({first, first + 1, first + 2});
  }
  return flat;
}

Result<Mesh> subdivide_sphere(SphereBase base, int level, SphereNormals normals) {
  if (level < 0 || level > kMaxSphereSubdivisionLevel) {
    return Error{"subdivide_sphere: level " + std::to_string(level) + " outside [0, " +
                 std::to_string(kMaxSphereSubdivisionLevel) + "]"};
  }
  Mesh mesh = base_polyhedron(base);
  for (int i = 0; i < level; ++i) mesh = subdivide_once(mesh);
  if (normals == SphereNormals::kFlat) return with_face_normals(mesh);
  return mesh;
}

}  // namespace candela::geom
