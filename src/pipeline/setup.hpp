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

// The viewport transformation (§2.11.1) as llvmpipe's draw module does it:
// NDC times 1/w, then one fused multiply-add per coordinate (its JIT code
// uses llvm.fmuladd, which becomes an FMA on the CPUs it runs on; an OSMesa
// probe of 3000 random stippled lines at 45 × 45 matched 2931 times with
// the fused rounding, 2881 without). Lines are set up in a second y, the
// one llvmpipe's line set-up sees (setup_line.hpp): line_scale_y and
// line_offset_y default to the GL ones; the pipeline flips them (−s,
// H − o) when lines run in rows counted from the top, as Mesa's state
// tracker flips the viewport of a window-system framebuffer.
struct WindowTransform {
  float scale_x = 0, offset_x = 0, scale_y = 0, offset_y = 0, scale_z = 0, offset_z = 0;
  float line_scale_y = 0, line_offset_y = 0;
};

WindowTransform make_window_transform(const Viewport& viewport);

struct WindowVertex {
  float x = 0, y = 0, z = 0;  // window coordinates
  float line_y = 0;           // y in the line set-up's space (see WindowTransform)
  float inverse_w = 1;
  Vec4 color;
  float fog = 0;  // the fog coordinate (vertex.hpp kVaryingFog)
};

WindowVertex to_window(const WindowTransform& transform, const ClipSpaceVertex& vertex);

struct DepthOffset {
  bool enabled = false;
  float factor = 0;
  float units = 0;  // already multiplied by r
};

DepthOffset make_depth_offset(const PolygonOffset& offset, PolygonMode mode, int depth_bits);

// An attribute as a plane over pixel centres: value(px, py) = origin +
// dx·px + dy·py, the centre of pixel (px, py) being (px + 1/2, py + 1/2).
struct Plane {
  float origin = 0, dx = 0, dy = 0;
  float at(int px, int py) const {
    return origin + dx * static_cast<float>(px) + dy * static_cast<float>(py);
  }
};

inline constexpr uint32_t kNoPhong = ~uint32_t{0};
inline constexpr uint32_t kNoImage = ~uint32_t{0};
inline constexpr uint32_t kNoTexture = ~uint32_t{0};
inline constexpr uint32_t kNoSmooth = ~uint32_t{0};

// What the rasterizer and the fragment stage need of one triangle: coverage
// (edges) and the interpolants. Lines and points are set up as triangles too
// (setup_line.hpp, setup_point.hpp), with their own interpolants, as in
// llvmpipe.
struct SetupTriangle {
  raster::TriangleSetup edges;
  double z_origin = 0, z_dx = 0, z_dy = 0;  // window depth, before clamping
  // Perspective-correct interpolation as llvmpipe does it: the planes of
  // 1/w and of colour/w, divided per fragment (§3.5.1 with Heckbert &
  // Moreton 1991). Flat shading uses constant colour planes (w ignored).
  Plane inverse_w;
  std::array<Plane, 4> color_over_w;
  // The fog coordinate over w: fog is interpolated whatever the shade
  // model, so `inverse_w` is a true plane for flat primitives too.
  Plane fog_over_w;
  uint32_t state = 0;  // the draw's FragmentState in the scene
  // Phong shading: the triangle's PhongTriangle in the scene (per-fragment
  // lighting, fragment_phong.hpp), or kNoPhong for every other triangle.
  uint32_t phong = kNoPhong;
  // A pixel rectangle's (Pipeline::draw_image): its PixelImage in the scene,
  // or kNoImage for every other triangle.
  uint32_t image = kNoImage;
  // A textured draw's: its TexturedTriangle in the scene (fragment_texture.hpp),
  // or kNoTexture.
  uint32_t texture = kNoTexture;
  // An antialiased point's or line's: its SmoothShape in the scene
  // (smooth_coverage.hpp), or kNoSmooth.
  uint32_t smooth = kNoSmooth;
  // A filled polygon's (§3.5.2: the polygon stipple masks polygons only, not
  // the lines and points of polygon mode LINE / POINT or of line primitives).
  bool filled_polygon = false;
  // Multisampling: the sample this copy of the triangle is rasterized for
  // (raster.cpp moves a copy to each sample's position), 0 otherwise.
  uint8_t sample = 0;

  double depth_at(int px, int py) const { return z_origin + z_dx * px + z_dy * py; }
};

// Plane through three (x, y) window positions with values a (pixel centres
// offset as in Plane). False, and flat planes, when the points are collinear.
struct PlaneGradient {
  double origin = 0, dx = 0, dy = 0;
};
PlaneGradient plane_through(const std::array<Vec2d, 3>& points, const std::array<double, 3>& a);
Plane to_float_plane(const PlaneGradient& gradient);
inline Plane constant_plane(float value) {
  return {value, 0, 0};
}

// Sets up (a, b, c) restricted to `clip`, or nullopt if no pixel can be hit.
// `flat`: colours are constant (all three vertices carry the provoking one).
// `margin`: raster::setup_triangle's (1 for coverage away from the centres).
std::optional<SetupTriangle> setup_window_triangle(const WindowVertex& a, const WindowVertex& b,
                                                   const WindowVertex& c, raster::PixelRect clip,
                                                   const DepthOffset& offset, bool flat,
                                                   int margin = 0);

}  // namespace candela::pipeline
