#include "raster/cull.hpp"

namespace candela::raster {

bool should_cull(double signed_area, CullState state) {
  return state.enabled &&
         is_culled_face(is_front_facing(signed_area, state.front_face), state.mode);
}

bool should_cull(std::span<const Vec2> window_vertices, CullState state) {
  return should_cull(polygon_signed_area(window_vertices), state);
}

bool should_cull(std::span<const Vec3> window_vertices, CullState state) {
  return should_cull(polygon_signed_area(window_vertices), state);
}

}  // namespace candela::raster
