// The mesh a radiosity solution is displayed with: the leaf elements with a
// radiance per vertex, the area-weighted mean of the elements around it
// (Cohen et al. 1986, "vertex radiosities"), for Gouraud interpolation —
// and with no T-vertex cracks: where a neighbour was split finer, the
// vertices it put on an element's edge ("hanging" vertices) would leave a
// crack or a colour seam, so such an element is fanned from its centre
// through all its boundary vertices instead.
//
// Consumes: a solved RadiosityMesh and the ambient radiance to add (ρ ×
//   ambient, solver.hpp ambient_radiance; zero for a converged solution).
// Produces: DisplayMesh — positions, one radiance per vertex, counter-
//   clockwise triangles; the input of the display renderer and of the
//   solution file (solution_io.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "geom/mesh.hpp"
#include "gi/radiosity/mesh.hpp"

namespace candela::gi::radiosity {

struct DisplayMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> radiance;  // per vertex, linear (HDR)
  std::vector<geom::Triangle> triangles;
  // Per triangle, its patch's emission and ρ: what a final gather needs
  // (render/radiosity_renderer.hpp). Not in the solution file: empty after
  // loading one.
  std::vector<Vec3> triangle_emission, triangle_reflectivity;
};

// Per mesh vertex: the area-weighted mean of the leaf elements using it as a
// corner (each with ρ × ambient added); vertices no leaf uses get zero.
std::vector<Vec3> vertex_radiance(const RadiosityMesh& mesh, Vec3 ambient);

DisplayMesh build_display_mesh(const RadiosityMesh& mesh, Vec3 ambient);

// For tests: the number of leaf-element edges that carry a vertex of the
// same surface strictly inside them in `mesh`, i.e. the T-vertices a naive
// display of the leaves would have.
size_t count_hanging_vertices(const RadiosityMesh& mesh);

}  // namespace candela::gi::radiosity
