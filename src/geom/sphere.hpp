// The unit sphere approximated by recursive subdivision of a regular
// polyhedron (Angel, "Interactive Computer Graphics", §6.6 "Approximation of
// a sphere by recursive subdivision", divide_triangle): at each level every
// triangle is split into four by its edge midpoints, and each midpoint is
// pushed onto the unit sphere (normalised).
//
// Consumes: the base solid (tetrahedron, octahedron, icosahedron), the level
//   k ≥ 0 and the normal style.
// Produces: a geom::Mesh with F0·4^k triangles (F0 = 4, 8, 20) and
//   counter-clockwise front faces seen from outside.
//   - SphereNormals::kSmooth: shared (welded) vertices, V = 2 + F/2 (Euler,
//     a closed genus-0 surface), normal = position (the exact sphere normal),
//     for Gouraud and Phong shading.
//   - SphereNormals::kFlat: three unshared vertices per triangle, each with
//     the face normal, for flat shading (V = 3F).
//   The level-by-level split with a midpoint cache yields the same triangles
//   as Angel's depth-first recursion, with each edge midpoint computed once.
// Errors: level < 0 or level > kMaxSphereSubdivisionLevel (20·4^8 = 1.3 M
//   triangles; level 9 would be 5 M) return an Error rather than exhausting
//   memory.
#pragma once

#include "core/result.hpp"
#include "geom/mesh.hpp"

namespace candela::geom {

enum class SphereBase { kTetrahedron, kOctahedron, kIcosahedron };
enum class SphereNormals { kFlat, kSmooth };

inline constexpr int kMaxSphereSubdivisionLevel = 8;

// The base solid inscribed in the unit sphere, welded, normals = positions.
Mesh base_polyhedron(SphereBase base);

Result<Mesh> subdivide_sphere(SphereBase base, int level, SphereNormals normals);

// One level of subdivision of a welded unit-sphere mesh (exposed for
// `candela explain`, which draws the levels one at a time).
Mesh subdivide_once(const Mesh& sphere);

// Unwelds a mesh: three vertices per triangle, each carrying the face normal
// (counter-clockwise convention).
Mesh with_face_normals(const Mesh& mesh);

}  // namespace candela::geom
