// Back-face culling by the sign of a polygon's window-space area, OpenGL 2.1
// spec §3.5.1 ("Basic Polygon Rasterization"), with glFrontFace and glCullFace.
//
// Consumes: a polygon's vertices in window coordinates (x right, y up; only
//   x and y are used), the front-face orientation and the cull mode.
// Produces: the signed area a, whether the polygon is front-facing, and
//   whether it is culled.
//
// §3.5.1: a = 1/2 * sum_{i=0}^{n-1} (x_i * y_{i+1} - x_{i+1} * y_i), indices
// mod n. With GL_CCW the polygon is front-facing when a > 0, with GL_CW when
// a < 0. So a zero-area polygon is back-facing under both (the spec's strict
// inequality) and is culled by GL_BACK; a NaN area (non-finite vertices)
// compares false both ways and is back-facing too. The sum runs in double so
// that large window coordinates do not lose the sign of small polygons.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec.hpp"
#include "raster/polygon_area.hpp"

namespace candela::raster {

// Values are GL's: GL_CW = 0x0900, GL_CCW = 0x0901.
enum class FrontFace : uint32_t { kClockwise = 0x0900, kCounterClockwise = 0x0901 };
// GL_FRONT = 0x0404, GL_BACK = 0x0405, GL_FRONT_AND_BACK = 0x0408.
enum class CullFace : uint32_t { kFront = 0x0404, kBack = 0x0405, kFrontAndBack = 0x0408 };

// GL's state for culling: glEnable(GL_CULL_FACE), glCullFace, glFrontFace,
// with GL's initial values.
struct CullState {
  bool enabled = false;
  CullFace mode = CullFace::kBack;
  FrontFace front_face = FrontFace::kCounterClockwise;
};

constexpr bool is_front_facing(double signed_area, FrontFace front_face) {
  return front_face == FrontFace::kCounterClockwise ? signed_area > 0 : signed_area < 0;
}

// Whether glCullFace(mode) discards a polygon of this facing.
constexpr bool is_culled_face(bool front_facing, CullFace mode) {
  switch (mode) {
    case CullFace::kFront:
      return front_facing;
    case CullFace::kBack:
      return !front_facing;
    case CullFace::kFrontAndBack:
      return true;
  }
  return false;
}

// The decision: true when culling is enabled and discards this polygon.
bool should_cull(double signed_area, CullState state);
bool should_cull(std::span<const Vec2> window_vertices, CullState state);
bool should_cull(std::span<const Vec3> window_vertices, CullState state);

}  // namespace candela::raster
