// 2-D clipping of points, segments and polylines against an axis-aligned window.
//
// Consumes: points / segments / polylines in window (or any 2-D) coordinates as
// float Vec2, and a closed window [xmin, xmax] × [ymin, ymax] (points on the
// boundary are inside).
// Produces: the visible part, or nothing. Clipped endpoints always lie inside
// the window (rounding overshoot is clamped away), so callers may index pixels
// with them after the usual floor.
//
// Algorithms:
//  - Cohen–Sutherland: outcodes and successive subdivision against the window
//    edges (Sproull & Sutherland 1968; Newman & Sproull, "Principles of
//    Interactive Computer Graphics", 2nd ed. 1979, §5.1; Foley et al.,
//    "Computer Graphics: Principles and Practice", §3.12.3).
//  - Liang–Barsky: the parametric segment p0 + t (p1 − p0), t ∈ [0, 1],
//    narrowed by one inequality p·t ≤ q per window edge to [t_enter, t_leave]
//    (Liang & Barsky, "A New Concept and Method for Line Clipping", ACM TOG
//    3(1), 1984).
//
// Both algorithms compute in double internally, so any finite float input
// (including ±1e30 and ±FLT_MAX, whose differences overflow float) clips
// without overflow. Non-finite input (NaN or ±Inf in a coordinate of the
// segment or the window) and inverted windows (xmin > xmax or ymin > ymax) are
// rejected. Cohen–Sutherland's subdivision loop is bounded (kCohenSutherlandMaxSteps).
//
// Trace variants record each step for `candela explain`; they run the same code
// as the fast functions (the fast ones pass a null trace).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/vec.hpp"

namespace candela::raster {

// Closed axis-aligned window.
struct ClipWindow {
  float xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

struct Segment2 {
  Vec2 p0, p1;
  friend constexpr bool operator==(Segment2, Segment2) = default;
};

// Outcode bits (Cohen–Sutherland). A point is inside iff its outcode is 0.
enum Outcode2 : uint8_t {
  kOutcodeInside = 0,
  kOutcodeLeft = 1,    // x < xmin
  kOutcodeRight = 2,   // x > xmax
  kOutcodeBottom = 4,  // y < ymin
  kOutcodeTop = 8,     // y > ymax
};

// The four window edges, in the order Liang–Barsky visits them.
enum class WindowEdge : uint8_t { kLeft, kRight, kBottom, kTop, kNone };

// In exact arithmetic Cohen–Sutherland needs at most 4 subdivisions (each
// endpoint is clipped at most once per axis); the bound leaves room for
// rounding and guarantees termination.
inline constexpr int kCohenSutherlandMaxSteps = 8;

// True when the window is finite and not inverted (a zero-width window is valid).
bool is_valid_window(const ClipWindow& window);

// Outcode of p; non-finite coordinates get all four bits (never inside).
uint8_t compute_outcode(Vec2 p, const ClipWindow& window);

// Point clipping: true iff p is finite and inside the closed window.
bool clip_point(Vec2 p, const ClipWindow& window);

std::optional<Segment2> clip_line_cohen_sutherland(Segment2 segment, const ClipWindow& window);
std::optional<Segment2> clip_line_liang_barsky(Segment2 segment, const ClipWindow& window);

// Visible pieces of the polyline through `points` (consecutive vertices joined).
// Each piece is a list of at least one point; a piece starts where the
// polyline enters the window (or at the first vertex) and ends where it
// leaves. Consecutive equal points are not repeated within a piece, so a
// polyline that only touches the window at a point gives a one-point piece.
// A one-vertex polyline is a point. Uses Liang–Barsky.
std::vector<std::vector<Vec2>> clip_polyline(std::span<const Vec2> points,
                                             const ClipWindow& window);

// ---- Trace variants ---------------------------------------------------------

enum class CohenSutherlandAction : uint8_t {
  kTrivialAccept,    // both outcodes 0: the current segment is the result
  kTrivialReject,    // outcodes share a bit: both endpoints beyond one edge
  kClipEndpoint,     // an outside endpoint moved onto `edge`
  kRejectInvalid,    // non-finite input or invalid window
  kRejectStepLimit,  // rounding kept an endpoint outside for too long (grazing)
};

struct CohenSutherlandStep {
  CohenSutherlandAction action = CohenSutherlandAction::kTrivialAccept;
  Segment2 segment;                     // current segment before this step
  uint8_t outcode0 = 0, outcode1 = 0;   // outcodes of segment.p0 / p1
  int endpoint = -1;                    // 0 or 1 for kClipEndpoint, else -1
  WindowEdge edge = WindowEdge::kNone;  // edge clipped against (kClipEndpoint)
  Vec2 new_point;                       // replacement endpoint (kClipEndpoint)
};

struct CohenSutherlandTrace {
  std::vector<CohenSutherlandStep> steps;
  std::optional<Segment2> result;
};

CohenSutherlandTrace trace_line_cohen_sutherland(Segment2 segment, const ClipWindow& window);

enum class LiangBarskyAction : uint8_t {
  kParallelInside,   // p = 0, q ≥ 0: segment parallel to the edge, on its inner side
  kParallelOutside,  // p = 0, q < 0: parallel and outside → reject
  kEntering,         // p < 0: t = q/p is a candidate for t_enter
  kLeaving,          // p > 0: t = q/p is a candidate for t_leave
};

struct LiangBarskyStep {
  WindowEdge edge = WindowEdge::kNone;
  LiangBarskyAction action = LiangBarskyAction::kParallelInside;
  double p = 0, q = 0;  // the inequality p·t ≤ q for this edge
  double t = 0;         // q / p (0 when p = 0)
  double t_enter_before = 0, t_leave_before = 1;
  double t_enter = 0, t_leave = 1;  // after this edge
  bool empty = false;               // t_enter > t_leave after this edge → reject
};

struct LiangBarskyTrace {
  bool invalid_input = false;  // non-finite input or invalid window: no steps
  // The steps run from p1 to p0: done when p0 is over 2^20 times farther from
  // the window than p1 (a huge endpoint), so the parameters keep precision.
  bool reversed = false;
  std::vector<LiangBarskyStep> steps;
  std::optional<Segment2> result;
};

LiangBarskyTrace trace_line_liang_barsky(Segment2 segment, const ClipWindow& window);

}  // namespace candela::raster
