// The DDA (digital differential analyser) line: a floating-point reference
// for Bresenham's line, for tests and teaching (Foley et al. §3.2.1).
//
// Consumes: two pixel indices p0, p1 (int32; the line runs between centres).
// Produces: visitor(x, y) for max(|dx|, |dy|) + 1 pixels from p0 to p1: one
//   per column (row) of the major axis, the minor coordinate being the true
//   line's, accumulated in double precision by a constant increment per step
//   and rounded to nearest, halves rounded up (std::floor(v + 0.5)).
//
// It differs from Bresenham's line only where the true line passes (within
// accumulated rounding) exactly half-way between two pixels: Bresenham breaks
// those ties towards the smaller coordinate, whatever the direction, while
// rounding the accumulated value depends on the direction and on the rounding
// error. The walk visits every pixel of the segment: it is a reference, not a
// framebuffer routine, so it takes no bounds.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/vec.hpp"

namespace candela::raster {

template <class Visitor>
void draw_line_dda(Vec2i p0, Vec2i p1, Visitor&& visitor) {
  const double dx = double(p1.x) - double(p0.x);
  const double dy = double(p1.y) - double(p0.y);
  const double steps = std::max(std::fabs(dx), std::fabs(dy));
  const double x_increment = steps > 0 ? dx / steps : 0.0;
  const double y_increment = steps > 0 ? dy / steps : 0.0;
  double x = p0.x;
  double y = p0.y;
  const auto count = static_cast<int64_t>(steps);
  for (int64_t i = 0; i <= count; ++i) {
    visitor(static_cast<int32_t>(std::floor(x + 0.5)), static_cast<int32_t>(std::floor(y + 0.5)));
    x += x_increment;
    y += y_increment;
  }
}

// Convenience for tests and tools (allocates).
std::vector<Vec2i> line_pixels_dda(Vec2i p0, Vec2i p1);

}  // namespace candela::raster
