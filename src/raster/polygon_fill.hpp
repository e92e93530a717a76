// Polygon scan conversion with an edge table (ET) and an active edge table
// (AET), after Foley, van Dam, Feiner & Hughes, "Computer Graphics: Principles
// and Practice", 2nd ed., §3.6 (and Newman & Sproull, ch. 16).
//
// Consumes: one or more closed contours of window-space vertices (x right,
//   y up; a contour's last vertex joins its first), a fill rule (even-odd or
//   non-zero winding) and a pixel rectangle to restrict the output to.
// Produces: horizontal spans (y, x_begin, x_end) with x_end exclusive, one
//   row at a time from bottom to top and left to right within a row, given to
//   a caller's visitor; or, for `candela explain`, a PolygonFillTrace holding
//   the edge table and every scanline's active edges, crossings and spans.
//
// Sampling: pixel (x, y) is filled when its centre (x + 0.5, y + 0.5) is
// inside the polygon under the fill rule. Arbitrary polygons are allowed:
// concave, self-intersecting, several contours (holes are contours whose
// winding cancels or flips parity).
//
// Centres exactly on an edge (the tie rule). An edge from (x0, y0) to (x1, y1)
// with y_lo = min(y0, y1), y_hi = max(y0, y1) meets scanline y when
//     y_lo <= y + 0.5 < y_hi            (bottom-inclusive, top-exclusive)
// and a crossing at x counts as lying to the left of centre x_c when
//     x <= x_c                          (left-inclusive, right-exclusive).
// A centre is inside when the crossings to its left give an odd count
// (even-odd) or a non-zero winding sum (non-zero). This equals sampling at
// the point (x_c + e, y_c + e^2) for an infinitesimal e > 0, so it is a
// well-defined point-in-polygon test for every polygon, and two polygons that
// share an edge never both fill a centre on it (nor leave it empty, when
// their union covers it). Horizontal edges meet no scanline. In GL's y-up
// window coordinates this is a "bottom-left" rule: bottom and left edges are
// in, top and right edges out. Seen y-down (after the PNG flip) it is D3D's
// top-left rule. It corresponds to Gallium's bottom_edge_rule, which we
// expect llvmpipe to apply to GL's lower-left-origin framebuffers (to be
// confirmed by the Mesa differential tests). The triangle rasterizer must use
// the same rule so triangles and polygons sharing an edge do not double-fill.
//
// Winding contributions: crossing a downward edge (y decreasing along the
// contour) from left to right adds +1 to the winding number, an upward edge
// adds -1, so a counter-clockwise contour's interior has winding +1 and a
// clockwise one's -1.
//
// Robustness: a polygon with any NaN or infinite vertex is rejected as a
// whole (no spans; the trace says why). Finite coordinates of any size
// (1e30) are computed in double and clamped to the rectangle before they
// become integers; work and memory are bounded by the number of edges and by
// the rows of the rectangle the polygon touches, never by its y-range. The
// x of each crossing is evaluated from the edge's lower end at every scanline
// (x_lo + (y_c - y_lo) * dx / dy) instead of accumulated by adding 1/slope,
// so long edges do not drift and exactly representable crossings are exact.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::raster {

enum class FillRule { kEvenOdd, kNonZero };

// Pixels x_begin <= x < x_end of row y.
struct Span {
  int y = 0, x_begin = 0, x_end = 0;
  friend constexpr bool operator==(Span, Span) = default;
};

using Contour = std::vector<Vec2>;

// One edge-table entry (Foley's ET record: ymax, x at ymin, 1/slope), with
// the scanlines it is active on already clamped to the rectangle.
struct ScanEdge {
  int contour = 0;    // index of the contour
  int vertex = 0;     // the edge runs from this vertex to the next
  int first_row = 0;  // first scanline (the ET bucket), clamped to the rect
  int end_row = 0;    // one past the last scanline, clamped to the rect
  double y_min = 0, y_max = 0;
  double x_at_y_min = 0;
  double dx = 0, dy = 0;     // x_at_y_max - x_at_y_min, y_max - y_min (> 0)
  double inverse_slope = 0;  // dx / dy, what Foley adds per scanline
  int winding = 0;           // +1 downward edge, -1 upward edge (see above)
};

// An active edge's intersection with the current scanline's centre line.
struct Crossing {
  int edge = 0;  // index into the edge table
  double x = 0;
  int winding = 0;        // the edge's contribution
  int winding_after = 0;  // winding number just right of this crossing
  bool inside_after = false;
};

enum class FillRejection { kNone, kNonFiniteVertex };

// The scan-conversion loop, one scanline per next_scanline() call. Both
// fill_polygon() and trace_polygon_fill() drive it, so a trace shows exactly
// what the fast path computed. Allocation: O(number of edges).
class PolygonScanner {
 public:
  PolygonScanner(std::span<const Contour> contours, FillRule rule, PixelRect rect);
  PolygonScanner(std::span<const Vec2> contour, FillRule rule, PixelRect rect);

  FillRejection rejection() const { return rejection_; }
  // Sorted by first_row, then by contour and vertex: the ET's buckets in order.
  std::span<const ScanEdge> edge_table() const { return edges_; }

  // Moves to the next scanline that has active edges (skipping empty ones);
  // false when the polygon or the rectangle is exhausted.
  bool next_scanline();

  int y() const { return y_; }
  // AET: indices into edge_table(), sorted by crossing x.
  std::span<const int> active_edges() const { return active_; }
  std::span<const Crossing> crossings() const { return crossings_; }
  // Maximal, disjoint, increasing spans of this row, inside the rectangle.
  std::span<const Span> spans() const { return spans_; }

 private:
  void build_edges(std::span<const Vec2> contour, int contour_index);
  void finish_edge_table();
  void update_active_edges();
  void compute_crossings();
  void compute_spans();

  FillRule rule_;
  PixelRect rect_;
  FillRejection rejection_ = FillRejection::kNone;
  std::vector<ScanEdge> edges_;
  size_t next_edge_ = 0;  // first ET entry not yet moved into the AET
  bool started_ = false;
  int y_ = 0;
  std::vector<int> active_;
  std::vector<Crossing> crossings_;
  std::vector<Span> spans_;
};

// Calls visitor(int y, int x_begin, int x_end) for every filled span, rows
// bottom to top, spans left to right, all inside rect and non-empty.
template <class Visitor>
void fill_polygon(std::span<const Contour> contours, FillRule rule, PixelRect rect,
                  Visitor&& visitor) {
  PolygonScanner scanner(contours, rule, rect);
  while (scanner.next_scanline())
    for (const Span& span : scanner.spans()) visitor(span.y, span.x_begin, span.x_end);
}

template <class Visitor>
void fill_polygon(std::span<const Vec2> contour, FillRule rule, PixelRect rect, Visitor&& visitor) {
  PolygonScanner scanner(contour, rule, rect);
  while (scanner.next_scanline())
    for (const Span& span : scanner.spans()) visitor(span.y, span.x_begin, span.x_end);
}

// All spans in a vector (convenience for tests and small callers).
std::vector<Span> polygon_spans(std::span<const Contour> contours, FillRule rule, PixelRect rect);

struct ScanlineStep {
  int y = 0;
  std::vector<int> active_edges;  // AET in x order (indices into edge_table)
  std::vector<Crossing> crossings;
  std::vector<Span> spans;
};

struct PolygonFillTrace {
  FillRule rule = FillRule::kEvenOdd;
  PixelRect rect;
  FillRejection rejection = FillRejection::kNone;
  std::vector<ScanEdge> edge_table;
  std::vector<ScanlineStep> scanlines;  // only scanlines with active edges
};

PolygonFillTrace trace_polygon_fill(std::span<const Contour> contours, FillRule rule,
                                    PixelRect rect);

std::string to_string(FillRule rule);

}  // namespace candela::raster
