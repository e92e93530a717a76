// Stage 4: facing and culling.
//
// Consumes: a clipped polygon in window coordinates (anything with x and y).
// Produces: whether it is front-facing (sign of the §3.5.1 area with
//   glFrontFace) and whether glCullFace discards it (raster/cull.hpp).
//   Facing also selects glPolygonMode front / back.
//
// Source: OpenGL 2.1 spec §3.5.1. The area is taken over the whole clipped
// polygon in window space, after the viewport transform (a viewport with a
// negative height cannot occur: glViewport rejects it).
#pragma once

#include <span>

#include "raster/cull.hpp"
#include "raster/polygon_area.hpp"

namespace candela::pipeline {

struct Facing {
  bool front = true;
  bool culled = false;
};

template <class WindowPoint>
Facing classify_facing(std::span<const WindowPoint> polygon, raster::CullState cull) {
  const double area = raster::polygon_signed_area(polygon);
  const bool front = raster::is_front_facing(area, cull.front_face);
  return {front, cull.enabled && raster::is_culled_face(front, cull.mode)};
}

}  // namespace candela::pipeline
