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
  return t;
}

WindowVertex to_window(const WindowTransform& t, const ClipSpaceVertex& v) {
  // Clipping guarantees w >= raster::kMinClipW > 0.
  const float inverse_w = 1.0f / v.position.w;
  WindowVertex out;
  out.x = v.position.x * inverse_w * t.scale_x + t.offset_x;
  out.y = v.position.y * inverse_w * t.scale_y + t.offset_y;
  out.z = v.position.z * inverse_w * t.scale_z + t.offset_z;
  out.inverse_w = inverse_w;
  out.color = {v.varyings[kVaryingColor], v.varyings[kVaryingColor + 1],
               v.varyings[kVaryingColor + 2], v.varyings[kVaryingColor + 3]};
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

std::optional<SetupTriangle> setup_window_triangle(const WindowVertex& a, const WindowVertex& b,
                                                   const WindowVertex& c, raster::PixelRect clip,
                                                   const DepthOffset& offset) {
  std::optional<raster::TriangleSetup> edges =
      raster::setup_triangle({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, clip);
  if (!edges) return std::nullopt;
  SetupTriangle t;
  t.edges = *edges;
  const std::array<const WindowVertex*, 3> v{&a, &b, &c};
  for (size_t i = 0; i < 3; ++i) {
    t.inverse_w[i] = v[i]->inverse_w;
    t.color[i] = v[i]->color;
  }
  // The depth plane through the unsnapped window positions, as llvmpipe
  // sets up its interpolants: with steep depth, snapping x and y to 1/256
  // pixel would move z by hundreds of 24-bit units.
  const double x0 = a.x, y0 = a.y, z0 = a.z;
  const double x1 = b.x - x0, y1 = b.y - y0, z1 = b.z - z0;
  const double x2 = c.x - x0, y2 = c.y - y0, z2 = c.z - z0;
  const double determinant = x1 * y2 - x2 * y1;
  if (determinant != 0 && std::isfinite(determinant)) {
    t.z_dx = (z1 * y2 - z2 * y1) / determinant;
    t.z_dy = (z2 * x1 - z1 * x2) / determinant;
  }
  // depth_at(px, py) is the plane at the pixel centre (px + 1/2, py + 1/2).
  t.z_origin = z0 + t.z_dx * (0.5 - x0) + t.z_dy * (0.5 - y0);
  if (offset.enabled) {
    const double slope = std::max(std::abs(t.z_dx), std::abs(t.z_dy));
    t.z_origin += slope * offset.factor + offset.units;
  }
  return t;
}

}  // namespace candela::pipeline
