// The signed area of a polygon by the OpenGL 2.1 §3.5.1 formula (the
// shoelace formula), summed in double: positive for counter-clockwise in
// window coordinates (x right, y up). Culling decides front and back faces by
// it; clipping uses it to drop polygons that only touch the window.
#pragma once

#include <cstddef>
#include <span>

#include "core/vec.hpp"

namespace candela::raster {

// Any point type with x and y (Vec2, Vec3, Vec4 window coordinates).
template <class Point>
double polygon_signed_area(std::span<const Point> vertices) {
  const size_t count = vertices.size();
  double twice_area = 0;
  for (size_t i = 0; i < count; ++i) {
    const Point& p = vertices[i];
    const Point& q = vertices[(i + 1) % count];
    twice_area += static_cast<double>(p.x) * static_cast<double>(q.y) -
                  static_cast<double>(q.x) * static_cast<double>(p.y);
  }
  return 0.5 * twice_area;
}

// The common 2-D case, callable with a std::vector<Vec2> directly.
inline double polygon_signed_area(std::span<const Vec2> vertices) {
  return polygon_signed_area<Vec2>(vertices);
}

}  // namespace candela::raster
