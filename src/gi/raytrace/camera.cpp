#include "gi/raytrace/camera.hpp"

#include <cmath>

#include "core/transform.hpp"

namespace candela::gi {

Ray primary_ray(const WorldCamera& camera, Vec2 window_position) {
  const float width = static_cast<float>(camera.size.x > 0 ? camera.size.x : 1);
  const float height = static_cast<float>(camera.size.y > 0 ? camera.size.y : 1);
  const float sx = window_position.x / width, sy = window_position.y / height;  // [0, 1]
  Ray ray;
  if (camera.orthographic) {
    ray.origin = {camera.left + (camera.right - camera.left) * sx,
                  camera.bottom + (camera.top - camera.bottom) * sy, 0.0f};
    ray.direction = {0.0f, 0.0f, -1.0f};
    return ray;
  }
  const float tan_half = std::tan(radians(camera.fov_y) * 0.5f);
  const float aspect = width / height;
  ray.origin = {0.0f, 0.0f, 0.0f};
  ray.direction =
      normalize(Vec3{(2.0f * sx - 1.0f) * tan_half * aspect, (2.0f * sy - 1.0f) * tan_half, -1.0f});
  return ray;
}

}  // namespace candela::gi
