// Scene shapes as triangle meshes, for the rasterizer (and for bounds):
// the sphere by recursive subdivision of an icosahedron (geom/sphere.hpp,
// Angel §6.6), the flat shapes as grids so that Gouraud shading sees a
// light's falloff across them, disks and cylinders as fans and strips.
//
// Consumes: a scene::Shape (object space).
// Produces: a valid geom::Mesh in object space (the object's transform is
//   applied later, by the modelview matrix), with counter-clockwise front
//   faces: outward for the sphere, box and cylinder; towards edge_u × edge_v
//   for a quad and towards `normal` for a plane or disk. Smooth normals on
//   curved surfaces, face normals on flat ones.
#pragma once

#include <cstddef>

#include "core/mat.hpp"
#include "geom/mesh.hpp"
#include "scene/scene.hpp"

namespace candela::scene {

geom::Mesh tessellate(const Shape& shape);

struct Bounds {
  Vec3 min{1e30f, 1e30f, 1e30f};
  Vec3 max{-1e30f, -1e30f, -1e30f};
  bool empty() const { return min.x > max.x; }
  void add(Vec3 p) {
    min = candela::min(min, p);
    max = candela::max(max, p);
  }
  void add(const Bounds& other) {
    if (!other.empty()) add(other.min), add(other.max);
  }
};

// The bounds of `mesh` after `transform`.
Bounds transformed_bounds(const geom::Mesh& mesh, const Mat4& transform);

// World-space bounds of every object in the scene, and the triangle count
// the rasterizer draws (both from the tessellation).
struct SceneGeometryStats {
  Bounds bounds;
  size_t triangles = 0;
};
SceneGeometryStats geometry_stats(const Scene& scene);

}  // namespace candela::scene
