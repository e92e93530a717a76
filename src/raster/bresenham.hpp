// Bresenham's line: the pixels of the segment between two integer pixels,
// found with integer arithmetic only (J. E. Bresenham, "Algorithm for computer
// control of a digital plotter", IBM Systems Journal 4(1), 1965), in the
// midpoint formulation (Pitteway 1967; Foley et al. §3.2.2).
//
// Consumes: two pixel indices p0, p1 (int32, window coordinates; the line runs
//   between the pixel centres) and, optionally, PixelRect to draw into.
// Produces: calls visitor(x, y) once per pixel, in order from p0 to p1; or a
//   BresenhamTrace for `candela explain` with the decision variable per step.
//
// Contract (tests/raster/bresenham_test.cpp checks each point):
// - Both endpoints are drawn: the line has max(|dx|, |dy|) + 1 pixels, one per
//   column when |dx| >= |dy| (x major) and one per row otherwise.
// - In each column (row) the pixel is the one nearest the true line, measured
//   along the minor axis, so every pixel is within half a pixel of it.
// - Tie-break: when the true line passes exactly half-way between two pixels
//   the one with the SMALLER minor coordinate is drawn. This is a geometric
//   rule, so the pixel set is the same whichever endpoint one starts from; the
//   walk implements it by testing `decision > 0` when the minor axis steps up
//   and `decision >= 0` when it steps down.
// - No overflow for any int32 endpoints: differences and the decision
//   variable are 64-bit. The unclipped walk visits up to 2^32 pixels; callers
//   drawing into a framebuffer use the PixelRect overload, which jumps to the
//   first visible pixel in closed form and walks at most the visible pixels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::raster {

namespace detail {

// The line in octant-free form: the walk advances one pixel along the major
// axis per step and sometimes one along the minor axis.
struct BresenhamSetup {
  int64_t major0 = 0, minor0 = 0;            // start pixel on the major/minor axes
  int64_t major_step = 1, minor_step = 1;    // direction of travel, ±1
  int64_t major_delta = 0, minor_delta = 0;  // |d major| >= |d minor| >= 0
  bool x_major = true;
  int64_t tie_threshold = 0;  // step the minor axis iff decision > tie_threshold
};

struct BresenhamStepRange {
  int64_t first = 0, last = -1;  // inclusive step indices along the major axis
  bool empty() const { return first > last; }
};

BresenhamSetup setup_bresenham(Vec2i p0, Vec2i p1);
// Minor-axis offset (in steps of minor_step) of the pixel at major step i:
// the closed form of the incremental walk, used to start it anywhere.
int64_t bresenham_minor_offset(const BresenhamSetup& setup, int64_t step);
// The decision variable at step i with minor offset j:
// D = 2·minor_delta·(i+1) − major_delta·(2j+1), i.e. 2·major_delta times the
// signed distance from the midpoint between the next two candidate pixels
// to the true line.
int64_t bresenham_decision(const BresenhamSetup& setup, int64_t step, int64_t offset);
BresenhamStepRange bresenham_steps_all(const BresenhamSetup& setup);
BresenhamStepRange bresenham_steps_within(const BresenhamSetup& setup, PixelRect bounds);

// The one walk that every public form uses. observer(x, y, decision, steps_minor)
// is called per pixel with the decision variable tested at that pixel and its
// outcome (whether the next pixel moves on the minor axis).
template <class Observer>
void walk_bresenham(const BresenhamSetup& setup, BresenhamStepRange range, Observer&& observer) {
  if (range.empty()) return;
  int64_t step = range.first;
  const int64_t offset = bresenham_minor_offset(setup, step);
  int64_t decision = bresenham_decision(setup, step, offset);
  int64_t major = setup.major0 + setup.major_step * step;
  int64_t minor = setup.minor0 + setup.minor_step * offset;
  const int64_t two_major_delta = 2 * setup.major_delta;
  const int64_t two_minor_delta = 2 * setup.minor_delta;
  for (;;) {
    const bool steps_minor = decision > setup.tie_threshold;
    const auto a = static_cast<int32_t>(major);
    const auto b = static_cast<int32_t>(minor);
    if (setup.x_major) {
      observer(a, b, decision, steps_minor);
    } else {
      observer(b, a, decision, steps_minor);
    }
    if (step == range.last) break;
    if (steps_minor) {
      minor += setup.minor_step;
      decision -= two_major_delta;
    }
    decision += two_minor_delta;
    major += setup.major_step;
    ++step;
  }
}

}  // namespace detail

// Fast form: visitor(int32_t x, int32_t y) per pixel from p0 to p1, no allocation.
template <class Visitor>
void draw_line_bresenham(Vec2i p0, Vec2i p1, Visitor&& visitor) {
  const detail::BresenhamSetup setup = detail::setup_bresenham(p0, p1);
  detail::walk_bresenham(setup, detail::bresenham_steps_all(setup),
                         [&](int32_t x, int32_t y, int64_t, bool) { visitor(x, y); });
}

// Clipped form: exactly the pixels of draw_line_bresenham(p0, p1) that lie in
// bounds, in the same order, in O(visible pixels + log |d|) time.
template <class Visitor>
void draw_line_bresenham(Vec2i p0, Vec2i p1, PixelRect bounds, Visitor&& visitor) {
  const detail::BresenhamSetup setup = detail::setup_bresenham(p0, p1);
  detail::walk_bresenham(setup, detail::bresenham_steps_within(setup, bounds),
                         [&](int32_t x, int32_t y, int64_t, bool) { visitor(x, y); });
}

// Convenience for tests and tools (allocates).
std::vector<Vec2i> line_pixels_bresenham(Vec2i p0, Vec2i p1);
std::vector<Vec2i> line_pixels_bresenham(Vec2i p0, Vec2i p1, PixelRect bounds);

// Trace form for `candela explain`: the same walk, recorded.
struct BresenhamTraceStep {
  Vec2i pixel;
  // The decision variable tested after plotting this pixel (see
  // bresenham_decision above for its meaning).
  int64_t decision = 0;
  // Whether the next pixel moves on the minor axis (a diagonal step); false
  // for the last pixel.
  bool minor_stepped = false;
};

struct BresenhamTrace {
  Vec2i start, end;
  bool x_major = true;
  int32_t major_step = 1, minor_step = 1;  // ±1: direction along each axis
  int64_t major_delta = 0, minor_delta = 0;
  // Increments: decision += 2·minor_delta every step, −= 2·major_delta on a
  // minor step. The first step's decision is 2·minor_delta − major_delta.
  int64_t initial_decision = 0;
  // The minor axis steps iff decision > tie_threshold (0 when the minor axis
  // goes up, −1 when it goes down: ties favour the smaller coordinate).
  int64_t tie_threshold = 0;
  bool truncated = false;  // more than max_steps pixels: only the first are recorded
  std::vector<BresenhamTraceStep> steps;
};

inline constexpr size_t kBresenhamTraceDefaultLimit = size_t{1} << 16;

BresenhamTrace trace_line_bresenham(Vec2i p0, Vec2i p1,
                                    size_t max_steps = kBresenhamTraceDefaultLimit);

}  // namespace candela::raster
