// Triangle setup: the first half of Candela's one triangle rasterizer.
//
// Consumes three window-space vertex positions (float x, y in pixels, GL
// window coordinates: x right, y up, pixel (x, y) covers [x, x+1) × [y, y+1)
// with its centre at (x + 0.5, y + 0.5)) and a pixel rectangle (scissor ∩
// viewport). Produces a TriangleSetup: the vertices snapped to fixed point
// with kSubpixelBits sub-pixel bits, three exact integer edge functions with
// the top-left fill rule folded in, the signed area (so the caller can cull)
// and the bounding box of candidate pixels clipped to the rectangle. Or
// std::nullopt when there is nothing to draw: zero area after snapping, a
// NaN / ±Inf / out-of-guard-band coordinate, or an empty clipped box.
//
// Sources: OpenGL 1.5 spec §3.5.1 (polygon rasterization: a fragment is
// produced for each pixel centre inside the polygon; depth is interpolated
// linearly in window space; §3.5.1 barycentrics), Pineda, "A Parallel
// Algorithm for Polygon Rasterization" (SIGGRAPH 1988) for edge functions,
// and the D3D10 / llvmpipe practice of fixed-point vertices with a top-left
// rule for pixel centres lying exactly on an edge.
//
// Fill convention: the top-left rule of D3D and llvmpipe, with "top" taken
// in the y-down memory view of the framebuffer (Image row 0 first), as
// llvmpipe applies it to GL. In GL window coordinates (y up) that means:
//   Each edge function E_i is oriented so that E_i > 0 strictly inside the
//   triangle whatever the input winding; its gradient (a, b) is the inward
//   normal. A pixel centre with E_i == 0 belongs to the triangle when edge i
//   is a "left" or a "top" edge:
//     left edge: the interior lies to its right (a > 0), in either view;
//     top edge:  horizontal with the interior at larger window y, i.e. the
//                edge with the SMALLER y in window coordinates (a == 0,
//                b > 0): the lower edge in GL's y-up picture, the upper one
//                in memory / a PNG written without flipping.
//   Right edges (a < 0) and the other horizontal edges (a == 0, b < 0)
//   exclude their centres. Two triangles sharing an edge see it with
//   opposite inward normals, so exactly one of them owns a centre on it:
//   shared edges are filled exactly once, for either winding of either
//   triangle. The whole rule is the predicate is_top_left_edge() below.
//   Checked against Mesa 22.3 OSMesa: llvmpipe fills exactly these pixels
//   (tests/raster/triangle_test.cpp, EdgesThroughPixelCentresMatchLlvmpipe;
//   and a one-off probe of 2000 random triangles with vertices inside a
//   128×128 viewport on a 1/16-pixel lattice, many on centres: identical);
//   softpipe owns the opposite edges (right and the larger-y horizontal),
//   which DESIGN.md says not to follow.
//
// Supported range (guard band): |x|, |y| <= kGuardBandPixels (2^15) for
// vertices, and the rectangle is clamped to the same band. The pipeline clips
// to the guard band before calling; anything beyond it is rejected, never
// wrapped. In 24.8 fixed point the edge coefficients fit 25 bits and the edge
// values 50 bits, so all products are exact in int64_t.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int32_t kSubpixelScale = 1 << kSubpixelBits;  // fixed-point units per pixel
inline constexpr int kTileSizeLog2 = 6;
inline constexpr int kTileSize = 1 << kTileSizeLog2;  // 64 × 64 pixel bins
inline constexpr int kBlockSizeLog2 = 3;
inline constexpr int kBlockSize = 1 << kBlockSizeLog2;  // 8 × 8 pixels: one uint64_t coverage mask
inline constexpr float kGuardBandPixels = 32768.0f;     // 2^15: |x|, |y| accepted
inline constexpr int kGuardBandLimit = 32768;
// Triangles whose bounding box is at most this many pixels wide and high have
// |edge value| < 2^30 anywhere within 9 pixels of the box: |a|, |b| <= 64·256
// and the distance to a vertex <= (64 + 9)·256, so 2·2^14·18688 < 2^30.
inline constexpr int kNarrowTriangleExtent = 64;

// A window-space point in 24.8 fixed point.
struct FixedPoint {
  int32_t x = 0, y = 0;
  friend constexpr bool operator==(FixedPoint, FixedPoint) = default;
};

// Snaps a coordinate to fixed point, rounding half up (floor(v·256 + 0.5)),
// or std::nullopt for NaN, ±Inf and |v| > kGuardBandPixels. Inline: setup
// calls it six times per triangle.
inline std::optional<int32_t> snap_to_fixed(float value) {
  // Written so that NaN fails the comparison and is rejected with ±Inf.
  if (!(value <= kGuardBandPixels && value >= -kGuardBandPixels)) return std::nullopt;
  // Exact in double (|value|·256 <= 2^23); truncation then a correction for
  // negatives is floor() without a libm call.
  const double scaled = static_cast<double>(value) * kSubpixelScale + 0.5;
  const auto truncated = static_cast<int32_t>(scaled);
  return truncated - (static_cast<double>(truncated) > scaled ? 1 : 0);
}

// E(x, y) = a·x + b·y + c over fixed-point coordinates (x, y); positive inside.
// `bias` is 0 for top-left edges and -1 otherwise, so that "covered" is the
// single test E + bias >= 0 (E is an integer, so E > 0 ⇔ E - 1 >= 0).
struct EdgeFunction {
  int64_t a = 0, b = 0, c = 0;
  int64_t bias = 0;

  // Exact value at the centre of pixel (px, py), without the bias.
  constexpr int64_t at_pixel_centre(int px, int py) const {
    return a * (int64_t{px} * kSubpixelScale + kSubpixelScale / 2) +
           b * (int64_t{py} * kSubpixelScale + kSubpixelScale / 2) + c;
  }
  constexpr bool covers_pixel(int px, int py) const { return at_pixel_centre(px, py) + bias >= 0; }
  // Change of the value per pixel step in x and in y.
  constexpr int64_t step_x() const { return a * kSubpixelScale; }
  constexpr int64_t step_y() const { return b * kSubpixelScale; }
};

// Everything traversal and interpolation need, computed once per triangle.
// Edge i is the edge opposite vertex i (from vertex i+1 to vertex i+2), so
// E_i / twice_area is the barycentric coordinate of vertex i (spec §3.5.1).
// Vertex indices always refer to the caller's order.
struct TriangleSetup {
  std::array<FixedPoint, 3> vertices;
  std::array<EdgeFunction, 3> edges;
  // Twice the signed area in fixed-point units (1/2^16 pixel²) of the caller's
  // vertex order: > 0 counter-clockwise (y up), < 0 clockwise; never 0.
  int64_t signed_twice_area = 0;
  // Candidate pixels: the bounding box of pixel centres that can be inside,
  // clipped to the rectangle given to setup. Never empty.
  PixelRect bounds;
  // 1 / twice_area(), for barycentrics (triangle_interpolate.hpp).
  double inverse_twice_area = 0.0;
  // Vertex extents within kNarrowTriangleExtent pixels: traversal may step the
  // edge functions inside a block in int32_t (see triangle_traverse.hpp).
  bool narrow = false;

  constexpr bool counter_clockwise() const { return signed_twice_area > 0; }
  constexpr int64_t twice_area() const {
    return signed_twice_area > 0 ? signed_twice_area : -signed_twice_area;
  }
  // Signed area in pixel² (for culling by size, polygon offset, LOD).
  double signed_area_pixels() const {
    return static_cast<double>(signed_twice_area) /
           (2.0 * double{kSubpixelScale} * double{kSubpixelScale});
  }
  constexpr bool covers_pixel(int px, int py) const {
    return bounds.contains(px, py) && edges[0].covers_pixel(px, py) &&
           edges[1].covers_pixel(px, py) && edges[2].covers_pixel(px, py);
  }
};

// True for an edge whose centres belong to the triangle under the top-left
// rule, from the edge's inward normal (a, b) in window coordinates: a left
// edge (a > 0) or the horizontal edge with the interior at larger y (b > 0),
// "top" in the y-down memory view (see the header comment).
constexpr bool is_top_left_edge(int64_t a, int64_t b) {
  return a > 0 || (a == 0 && b > 0);
}

// Sets up the triangle (v0, v1, v2) clipped to `clip`. Both windings are
// rasterized; cull on setup->counter_clockwise() before traversal if needed.
// `margin` (0 or 1) grows the candidate box by that many pixels: for
// coverage tested away from pixel centres (multisampling, polygon
// antialiasing), where a sliver between centres still covers samples.
std::optional<TriangleSetup> setup_triangle(Vec2 v0, Vec2 v1, Vec2 v2, PixelRect clip,
                                            int margin = 0);

}  // namespace candela::raster
