// Hidden-surface removal by the painter's algorithm (depth sort), with the
// overlap tests of Newell, Newell & Sancha, "A solution to the hidden surface
// problem", Proc. ACM Annual Conference 1972; and, for comparison, the same
// polygons drawn through a z-buffer (raster/depth.hpp).
//
// Consumes: planar polygons with vertices in window space: x, y in pixels
//   (x right, y up, Image row r = window y = r), z = window depth where
//   LARGER z IS FARTHER, as with GL's default glDepthRange(0, 1) and
//   glDepthFunc(GL_LESS); the viewer looks along +z. Each has a flat colour.
// Produces: a far-to-near drawing order (indices into the input), conflicts
//   found while ordering, and images drawn in that order (each polygon
//   overwrites what is behind it) or through a depth buffer.
//
// Coverage is the scan converter's (raster/polygon_fill.hpp, non-zero rule,
// pixel centres). The z-buffer takes each pixel's depth from the polygon's
// plane equation (Newell's normal, Sutherland, Sproull & Schumacker 1974) at
// the pixel centre.
//
// Known failures of the painter's algorithm, which no ordering can fix:
//  - Cyclic overlap: A covers part of B, B part of C and C part of A (three
//    sticks in a pinwheel). Any order draws at least one of the overlaps
//    wrongly. Newell's method detects the cycle (a polygon that must move in
//    front of the list twice) and reports it; the fix, splitting a polygon
//    along another's plane, is not done here, so the image is still wrong.
//  - Interpenetrating polygons: each pierces the other's plane, so each is in
//    front over part of their overlap; a per-polygon order cannot be right.
//    Reported as kStraddle (the plane tests fail both ways; this can also
//    happen without interpenetration, when only a split would order them).
//  - The simple sort by one depth per polygon (farthest vertex or centroid)
//    is wrong whenever that key disagrees with the depth at the overlap (a
//    long tilted polygon in front of a small one that lies behind its far
//    end); Newell's tests repair those cases.
// Equal depths draw in input order (the later polygon wins, as the z-buffer
// with GL_LEQUAL would; with GL_LESS the earlier one wins).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/image.hpp"
#include "core/vec.hpp"
#include "raster/depth.hpp"
#include "raster/polygon_fill.hpp"

namespace candela::raster {

struct DepthPolygon {
  std::vector<Vec3> vertices;  // window space; z larger = farther
  Rgba8 color;
};

// a*x + b*y + c*z + d = 0 with c >= 0, so the normal points away from the
// viewer (towards larger z): positive values are behind the plane.
struct Plane {
  double a = 0, b = 0, c = 0, d = 0;
  double signed_distance(Vec3 p) const { return a * p.x + b * p.y + c * p.z + d; }
};

// Newell's normal through the vertex centroid; nullopt for fewer than three
// vertices, non-finite vertices or a zero normal (collinear points).
std::optional<Plane> polygon_plane(std::span<const Vec3> vertices);

// Depth of the plane at (x, y); nullopt when the plane is edge-on (c ~ 0).
std::optional<double> plane_depth_at(const Plane& plane, double x, double y);

enum class DepthSortKey { kFarthestVertex, kCentroid };

// The simple painter's sort: indices far to near by one depth per polygon,
// stable (equal keys keep input order). Polygons with non-finite depth sort
// first (they draw nothing).
std::vector<int> depth_sort_far_to_near(std::span<const DepthPolygon> polygons, DepthSortKey key);

enum class OrderingProblem {
  kCycle,     // polygons that obscure each other in a cycle
  kStraddle,  // two polygons each partly in front of the other's plane
};

struct OrderingConflict {
  OrderingProblem problem = OrderingProblem::kCycle;
  std::vector<int> polygons;  // for a cycle, in the order they had to move
};

// Which of Newell's tests settled a pair (P before Q is safe).
enum class NewellTest {
  kNone,                 // all failed
  kNotDrawable,          // a polygon is empty or non-finite: draws nothing
  kDepthRangesDisjoint,  // Q wholly nearer than P
  kXExtentsDisjoint,     // test 1
  kYExtentsDisjoint,     // test 2
  kPBehindQPlane,        // test 3
  kQInFrontOfPPlane,     // test 4
  kNoCommonPixel,        // test 5
};

enum class NewellAction {
  kPassed,    // `test` showed P may be drawn before Q
  kMovedQ,    // all failed, the swapped tests passed: Q moved to the front
  kCycle,     // ... but Q had moved before: cycle reported
  kStraddle,  // all failed both ways: conflict reported
  kDrawn,     // P drawn (q = -1)
};

// One step of the sort, for `candela explain`.
struct NewellStep {
  NewellAction action = NewellAction::kPassed;
  int p = -1, q = -1;
  NewellTest test = NewellTest::kNone;
};

struct NewellSortResult {
  std::vector<int> order;  // far to near
  int moves = 0;           // times a polygon was moved ahead of another
  std::vector<OrderingConflict> conflicts;
  std::vector<NewellStep> steps;  // only from trace_depth_sort_newell
};

// Newell–Newell–Sancha: sort by farthest vertex, then before drawing the
// farthest polygon P check every Q whose depth range overlaps P's:
//  1-2. disjoint x or y extents;  3. P wholly behind Q's plane;
//  4. Q wholly in front of P's plane;  5. no common pixel centre inside
//  `viewport` (exact for the image: the scan converter's coverage).
// If all fail and Q wholly behind P's plane or P wholly in front of Q's
// plane, Q moves to the front of the list; a Q moved before is a cycle.
// Conflicts are reported and P is drawn anyway (no splitting). Work:
// O(n^2) tests plus the pixel overlap test, bounded by viewport's size.
NewellSortResult depth_sort_newell(std::span<const DepthPolygon> polygons, PixelRect viewport);
// The same sort, also recording every test and move in `steps`.
NewellSortResult trace_depth_sort_newell(std::span<const DepthPolygon> polygons,
                                         PixelRect viewport);

// Draws polygons in `order` (far to near), each overwriting the image.
void draw_polygons_in_order(ImageRgba8& image, std::span<const DepthPolygon> polygons,
                            std::span<const int> order);

// Draws polygons in input order through the depth buffer (same size as
// image) with the plane depth at each pixel centre.
void draw_polygons_depth_buffered(ImageRgba8& image, DepthBuffer& depth,
                                  std::span<const DepthPolygon> polygons, DepthState state = {});

}  // namespace candela::raster
