// Sutherland–Hodgman polygon clipping against a convex 2-D window.
//
// Consumes: a polygon (a closed loop of float Vec2 vertices, either
// orientation, convex or not) and a convex window given as its vertices in
// counter-clockwise order (positive signed area with x right, y up); the
// axis-aligned ClipWindow is one such window.
// Produces: the clipped polygon, as a new vertex list in the input's
// orientation, or an empty list when nothing of positive extent remains.
//
// Algorithm: Sutherland & Hodgman, "Reentrant Polygon Clipping", CACM 17(1),
// 1974: the polygon passes through one clipper per window edge; each keeps the
// part on the inner (left) side of its edge, the boundary included.
//
// Contract details:
//  - Arithmetic is in double. An intersection is always interpolated from the
//    inside vertex towards the outside one, so two polygons sharing an edge
//    get bit-identical new vertices there (no cracks).
//  - Consecutive duplicate vertices are removed from the result, and a result
//    with fewer than 3 vertices (a point or a segment: the polygon only
//    touches the window) is returned empty.
//  - A concave polygon whose clipped part falls apart comes back as one loop
//    joined by zero-area "bridge" edges along the window boundary, as the
//    algorithm prescribes; its area is still exact.
//  - Non-finite vertices, polygons with fewer than 3 vertices, and windows
//    that are not convex, not counter-clockwise, degenerate (zero area) or
//    non-finite give an empty result.
#pragma once

#include <span>
#include <vector>

#include "core/vec.hpp"
#include "raster/clip2d.hpp"
#include "raster/polygon_area.hpp"

namespace candela::raster {

// True for a finite, convex, counter-clockwise polygon of positive area
// (collinear consecutive vertices are allowed).
bool is_convex_ccw(std::span<const Vec2> polygon);

// The window (xmin, ymin) (xmax, ymin) (xmax, ymax) (xmin, ymax).
std::vector<Vec2> window_polygon(const ClipWindow& window);

std::vector<Vec2> clip_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                  std::span<const Vec2> convex_window);
std::vector<Vec2> clip_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                  const ClipWindow& window);

struct SutherlandHodgmanTrace {
  bool invalid_input = false;  // bad polygon or window: no stages
  // after_edge[i]: the polygon after clipping against window edge
  // (window[i], window[i + 1 mod n]), before clean-up of duplicates.
  std::vector<std::vector<Vec2>> after_edge;
  std::vector<Vec2> result;  // identical to the untraced function's result
};

SutherlandHodgmanTrace trace_polygon_sutherland_hodgman(std::span<const Vec2> polygon,
                                                        std::span<const Vec2> convex_window);

}  // namespace candela::raster
