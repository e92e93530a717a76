// Stage 5: triangle setup.
//
// Consumes: clipped vertices in clip coordinates and the viewport.
// Produces: WindowVertex (perspective divide and viewport transform, spec
//   §2.11.1: x_w = (w/2)·x_d + (x + w/2), z_w = ((f − n)/2)·z_d + (n + f)/2)
//   and SetupTriangle: the fixed-point edge functions of
//   raster/triangle_setup.hpp (fill rule as llvmpipe), the depth plane in
//   window space with polygon offset (§3.5.5) folded in, and what
//   perspective-correct interpolation needs (1/w and the colours).
//
// Depth: linear in window space (§3.5.1) as a plane over pixel centres,
// z(px, py) = z_origin + z_dx·px + z_dy·py, evaluated in double (a 24-bit
// buffer needs more than float barycentrics give), through the unsnapped
// window positions as llvmpipe's interpolants are (the snapped ones the edge
// functions use would move steep depth by hundreds of 24-bit units).
// Polygon offset (§3.5.5): o = m·factor + r·units with m = max(|∂z/∂x|,
// |∂z/∂y|). r is llvmpipe's: 2 / (2^bits − 1) for a unorm depth buffer
// (probe: units = 1 moves a 16-bit value by 2, a 24-bit one by 1 or 2).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "core/vec.hpp"
#include "pipeline/draw_state.hpp"
#include "pipeline/vertex.hpp"
#include "raster/triangle_setup.hpp"

namespace candela::pipeline {

struct WindowTransform {
  float scale_x = 0, offset_x = 0, scale_y = 0, offset_y = 0, scale_z = 0, offset_z = 0;
};

WindowTransform make_window_transform(const Viewport& viewport);

struct WindowVertex {
  float x = 0, y = 0, z = 0;  // window coordinates
  float inverse_w = 1;
  Vec4 color;
};

WindowVertex to_window(const WindowTransform& transform, const ClipSpaceVertex& vertex);

struct DepthOffset {
  bool enabled = false;
  float factor = 0;
  float units = 0;  // already multiplied by r
};

DepthOffset make_depth_offset(const PolygonOffset& offset, PolygonMode mode, int depth_bits);

struct SetupTriangle {
  raster::TriangleSetup edges;
  double z_origin = 0, z_dx = 0, z_dy = 0;
  std::array<float, 3> inverse_w{};
  std::array<Vec4, 3> color{};
  uint32_t state = 0;  // the draw's FragmentState in the scene

  double depth_at(int px, int py) const { return z_origin + z_dx * px + z_dy * py; }
};

// Sets up (a, b, c) restricted to `clip`, or nullopt if no pixel can be hit.
std::optional<SetupTriangle> setup_window_triangle(const WindowVertex& a, const WindowVertex& b,
                                                   const WindowVertex& c, raster::PixelRect clip,
                                                   const DepthOffset& offset);

}  // namespace candela::pipeline
