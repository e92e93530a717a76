// Primary rays of the scene camera, in eye space: the inverse of the
// rasterizer's projection (gluPerspective / glOrtho, OpenGL 2.1 §2.11), so a
// ray through a pixel centre meets the surface the rasterizer draws there.
//
// Consumes: the camera (world.hpp) and a position on the image in window
//   coordinates (pixels, x right, y up; a pixel centre is (x + ½, y + ½)).
// Produces: the ray from the eye (perspective) or the view plane z = 0
//   (orthographic) through that position, direction of unit length.
#pragma once

#include "core/vec.hpp"
#include "gi/raytrace/ray.hpp"
#include "gi/raytrace/world.hpp"

namespace candela::gi {

Ray primary_ray(const WorldCamera& camera, Vec2 window_position);

}  // namespace candela::gi
