// Barycentric interpolation over a set-up triangle.
//
// Consumes a TriangleSetup and a pixel (x, y) reported by traversal.
// Produces the screen-space barycentrics (l0, l1, l2) of the pixel centre,
// exact edge values divided by the exact area (OpenGL 1.5 spec §3.5.1,
// l_i = A(p, p_{i+1}, p_{i+2}) / A(p0, p1, p2)); perspective-correct
// barycentrics from 1/w at the vertices (spec §3.5.1, Heckbert &
// Moreton, "Interpolation for Polygon Texture Mapping and Shading", 1991):
//   b_i = l_i·(1/w_i) / Σ_j l_j·(1/w_j);
// and window depth, which the spec interpolates linearly in screen space
// (z = Σ l_i·z_i). Barycentrics refer to the snapped (fixed-point)
// vertices, i.e. the triangle traversal actually rasterized.
#pragma once

#include <cmath>

#include "core/vec.hpp"
#include "raster/triangle_setup.hpp"

namespace candela::raster {

// Screen-space barycentrics of the centre of pixel (px, py); they sum to 1 (to
// rounding) and are all >= 0 for a covered pixel.
inline Vec3 screen_barycentrics(const TriangleSetup& setup, int px, int py) {
  const double l0 =
      static_cast<double>(setup.edges[0].at_pixel_centre(px, py)) * setup.inverse_twice_area;
  const double l1 =
      static_cast<double>(setup.edges[1].at_pixel_centre(px, py)) * setup.inverse_twice_area;
  return {static_cast<float>(l0), static_cast<float>(l1), static_cast<float>(1.0 - l0 - l1)};
}

// Screen-space barycentrics at the centre of pixel (px, py) and their change
// per pixel step in x: a span visitor computes them once per span and adds
// `per_pixel_x` per pixel (spans are at most 64 pixels, so the float sum
// stays within ~1e-5 of the exact value).
struct BarycentricRow {
  Vec3 at;
  Vec3 per_pixel_x;
};

inline BarycentricRow screen_barycentrics_along_row(const TriangleSetup& setup, int px, int py) {
  const double d0 = static_cast<double>(setup.edges[0].step_x()) * setup.inverse_twice_area;
  const double d1 = static_cast<double>(setup.edges[1].step_x()) * setup.inverse_twice_area;
  return {screen_barycentrics(setup, px, py),
          {static_cast<float>(d0), static_cast<float>(d1), static_cast<float>(-d0 - d1)}};
}

// Perspective-correct barycentrics from screen-space ones and 1/w per vertex.
// Falls back to the screen-space ones when the weights vanish (all 1/w zero
// or not finite), so callers never see NaN from valid screen barycentrics.
inline Vec3 perspective_barycentrics(Vec3 screen, Vec3 inverse_w) {
  const Vec3 weighted{screen.x * inverse_w.x, screen.y * inverse_w.y, screen.z * inverse_w.z};
  const float sum = weighted.x + weighted.y + weighted.z;
  if (!(sum != 0.0f) || !std::isfinite(sum)) return screen;
  const float inverse_sum = 1.0f / sum;
  return {weighted.x * inverse_sum, weighted.y * inverse_sum, weighted.z * inverse_sum};
}

// Σ b_i·v_i: any per-vertex scalar (depth with screen barycentrics, colours
// and texture coordinates with perspective-correct ones).
inline float interpolate(Vec3 barycentrics, Vec3 values) {
  return barycentrics.x * values.x + barycentrics.y * values.y + barycentrics.z * values.z;
}

// Window depth at a pixel centre, linear in screen space (spec §3.5.1).
inline float interpolate_depth(Vec3 screen_barycentrics, Vec3 vertex_depths) {
  return interpolate(screen_barycentrics, vertex_depths);
}

}  // namespace candela::raster
