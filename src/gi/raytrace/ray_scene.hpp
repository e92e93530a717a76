// A World made traceable: its acceleration structure, built once, and the
// surface at a hit (position, geometric and shading normals, material) —
// what both integrators need between "which primitive" and "what colour".
//
// Consumes: a World (world.hpp), kept by reference (it must outlive this).
// Produces: nearest/any hits and SurfacePoints in eye space.
//
// Shading normals: a mesh's vertex normals interpolated with the hit's
// barycentric weights and carried by the inverse transpose of the object's
// matrix, then normalised (as GL_NORMALIZE does for the rasterizer); a
// sphere's analytic normal. A zero or non-finite shading normal falls back
// to the geometric one, so a bad mesh cannot make NaN colours.
#pragma once

#include <vector>

#include "core/mat.hpp"
#include "gi/raytrace/accel.hpp"
#include "gi/raytrace/world.hpp"

namespace candela::gi {

struct SurfacePoint {
  Vec3 position;
  Vec3 geometric_normal;   // unit; the front face's side (counter-clockwise winding)
  Vec3 shading_normal;     // unit; same hemisphere as geometric_normal
  bool front_face = true;  // the ray arrived on the geometric normal's side
  uint32_t object = 0;
  const SurfaceMaterial* material = nullptr;
  int area_light = -1;
};

class RayScene {
 public:
  explicit RayScene(const World& world, const BvhBuildOptions& options = {});

  const World& world() const { return world_; }
  const Accel& accel() const { return accel_; }

  bool intersect(const Ray& ray, Hit& hit) const { return accel_.intersect(ray, hit); }
  bool occluded(const Ray& ray) const { return accel_.occluded(ray); }
  SurfacePoint surface(const Ray& ray, const Hit& hit) const;

 private:
  const World& world_;
  Accel accel_;
  std::vector<Mat3> normal_matrices_;  // per instance
  std::vector<Mat4> world_to_object_;  // per instance
};

// A ray origin moved off the surface along its geometric normal, to the
// side `direction` leaves by, far enough that the new ray cannot hit the
// surface it starts on (scaled with the coordinates' magnitude).
Vec3 offset_ray_origin(const SurfacePoint& surface, Vec3 direction);

}  // namespace candela::gi
