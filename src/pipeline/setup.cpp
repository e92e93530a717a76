#include "pipeline/setup.hpp"

#include <algorithm>
#include <cmath>

namespace candela::pipeline {

WindowTransform make_window_transform(const Viewport& viewport) {
  WindowTransform t;
  t.scale_x = static_cast<float>(viewport.width) * 0.5f;
  t.offset_x = static_cast<float>(viewport.x) + t.scale_x;
  t.scale_y = static_cast<float>(viewport.height) * 0.5f;
  t.offset_y = static_cast<float>(viewport.y) + t.scale_y;
  t.scale_z = static_cast<float>((viewport.depth_far - viewport.depth_near) * 0.5);
  t.offset_z = static_cast<float>((viewport.depth_far + viewport.depth_near) * 0.5);
  t.line_scale_y = t.scale_y;
  t.line_offset_y = t.offset_y;
  return t;
}

WindowVertex to_window(const WindowTransform& t, const ClipSpaceVertex& v) {
  // Clipping guarantees w >= raster::kMinClipW > 0.
  const float inverse_w = 1.0f / v.position.w;
  WindowVertex out;
  const float ndc_y = v.position.y * inverse_w;
  out.x = std::fma(v.position.x * inverse_w, t.scale_x, t.offset_x);
  out.y = std::fma(ndc_y, t.scale_y, t.offset_y);
  out.line_y = std::fma(ndc_y, t.line_scale_y, t.line_offset_y);
  out.z = v.position.z * inverse_w * t.scale_z + t.offset_z;
  out.inverse_w = inverse_w;
  out.color = {v.varyings[kVaryingColor], v.varyings[kVaryingColor + 1],
               v.varyings[kVaryingColor + 2], v.varyings[kVaryingColor + 3]};
  out.fog = v.varyings[kVaryingFog];
  return out;
}

DepthOffset make_depth_offset(const PolygonOffset& offset, PolygonMode mode, int depth_bits) {
  DepthOffset d;
  d.enabled = mode == PolygonMode::kFill   ? offset.fill
              : mode == PolygonMode::kLine ? offset.line
                                           : offset.point;
  if (!d.enabled) return d;
  const double max_value = depth_bits >= 32 ? 4294967295.0
                           : depth_bits > 0 ? static_cast<double>((1u << depth_bits) - 1u)
                                            : 16777215.0;
  d.factor = offset.factor;
  d.units = static_cast<float>(offset.units * 2.0 / max_value);
  return d;
}

PlaneGradient plane_through(const std::array<Vec2d, 3>& p, const std::array<double, 3>& a) {
  const double x1 = p[1].x - p[0].x, y1 = p[1].y - p[0].y, a1 = a[1] - a[0];
  const double x2 = p[2].x - p[0].x, y2 = p[2].y - p[0].y, a2 = a[2] - a[0];
  const double determinant = x1 * y2 - x2 * y1;
  PlaneGradient g;
  if (determinant != 0 && std::isfinite(determinant)) {
    g.dx = (a1 * y2 - a2 * y1) / determinant;
    g.dy = (a2 * x1 - a1 * x2) / determinant;
  }
  g.origin = a[0] + g.dx * (0.5 - p[0].x) + g.dy * (0.5 - p[0].y);
  return g;
}

Plane to_float_plane(const PlaneGradient& g) {
  return {static_cast<float>(g.origin), static_cast<float>(g.dx), static_cast<float>(g.dy)};
}

std::optional<SetupTriangle> setup_window_triangle(const WindowVertex& a, const WindowVertex& b,
                                                   const WindowVertex& c, raster::PixelRect clip,
                                                   const DepthOffset& offset, bool flat,
                                                   int margin) {
  std::optional<raster::TriangleSetup> edges =
      raster::setup_triangle({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, clip, margin);
  if (!edges) return std::nullopt;
  SetupTriangle t;
  t.edges = *edges;
  t.filled_polygon = true;
  // The planes go through the unsnapped window positions, as llvmpipe sets
  // up its interpolants: with steep depth, snapping x and y to 1/256 pixel
  // would move z by hundreds of 24-bit units.
  const std::array<Vec2d, 3> p{Vec2d{a.x, a.y}, Vec2d{b.x, b.y}, Vec2d{c.x, c.y}};
  const PlaneGradient z = plane_through(p, {a.z, b.z, c.z});
  t.z_origin = z.origin;
  t.z_dx = z.dx;
  t.z_dy = z.dy;
  t.inverse_w = to_float_plane(plane_through(p, {a.inverse_w, b.inverse_w, c.inverse_w}));
  t.fog_over_w = to_float_plane(plane_through(
      p, {static_cast<double>(a.fog) * a.inverse_w, static_cast<double>(b.fog) * b.inverse_w,
          static_cast<double>(c.fog) * c.inverse_w}));
  if (flat) {
    for (int k = 0; k < 4; ++k) t.color_over_w[static_cast<size_t>(k)] = constant_plane(c.color[k]);
  } else {
    for (int k = 0; k < 4; ++k)
      t.color_over_w[static_cast<size_t>(k)] =
          to_float_plane(plane_through(p, {static_cast<double>(a.color[k]) * a.inverse_w,
                                           static_cast<double>(b.color[k]) * b.inverse_w,
                                           static_cast<double>(c.color[k]) * c.inverse_w}));
  }
  if (offset.enabled) {
    const double slope = std::max(std::abs(t.z_dx), std::abs(t.z_dy));
    t.z_origin += slope * offset.factor + offset.units;
  }
  return t;
}

}  // namespace candela::pipeline
