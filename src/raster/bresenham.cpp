#include "raster/bresenham.hpp"

#include <algorithm>

namespace candela::raster {
namespace detail {

BresenhamSetup setup_bresenham(Vec2i p0, Vec2i p1) {
  const int64_t dx = int64_t{p1.x} - p0.x;
  const int64_t dy = int64_t{p1.y} - p0.y;
  BresenhamSetup setup;
  // x is major on exact diagonals too; |dx| and |dy| do not depend on the
  // direction, so neither does the choice of axis.
  setup.x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
  const int64_t d_major = setup.x_major ? dx : dy;
  const int64_t d_minor = setup.x_major ? dy : dx;
  setup.major0 = setup.x_major ? p0.x : p0.y;
  setup.minor0 = setup.x_major ? p0.y : p0.x;
  setup.major_step = d_major < 0 ? -1 : 1;
  setup.minor_step = d_minor < 0 ? -1 : 1;
  setup.major_delta = d_major < 0 ? -d_major : d_major;
  setup.minor_delta = d_minor < 0 ? -d_minor : d_minor;
  // Ties go to the smaller minor coordinate: when walking towards smaller
  // coordinates a tie (decision == 0) must step.
  setup.tie_threshold = setup.minor_step > 0 ? 0 : -1;
  return setup;
}

int64_t bresenham_minor_offset(const BresenhamSetup& setup, int64_t step) {
  if (setup.major_delta == 0) return 0;
  // step < 2^32 and minor_delta < 2^32, so the product fits in 64 unsigned bits.
  const uint64_t product = static_cast<uint64_t>(step) * static_cast<uint64_t>(setup.minor_delta);
  const auto major_delta = static_cast<uint64_t>(setup.major_delta);
  const uint64_t quotient = product / major_delta;
  const uint64_t twice_remainder = 2 * (product % major_delta);
  // Round step·minor/major to the nearest integer, ties as tie_threshold says.
  const bool round_up =
      setup.tie_threshold == 0 ? twice_remainder > major_delta : twice_remainder >= major_delta;
  return static_cast<int64_t>(quotient) + (round_up ? 1 : 0);
}

int64_t bresenham_decision(const BresenhamSetup& setup, int64_t step, int64_t offset) {
  if (setup.major_delta == 0) return 2 * setup.minor_delta - setup.major_delta;
  // 2·minor·(i+1) − major·(2j+1) = 2·(i·minor − j·major) + 2·minor − major,
  // where i·minor − j·major = remainder − (j − quotient)·major is small even
  // when i·minor is not.
  const uint64_t product = static_cast<uint64_t>(step) * static_cast<uint64_t>(setup.minor_delta);
  const auto major_delta = static_cast<uint64_t>(setup.major_delta);
  const auto quotient = static_cast<int64_t>(product / major_delta);
  const auto remainder = static_cast<int64_t>(product % major_delta);
  const int64_t residual = remainder - (offset - quotient) * setup.major_delta;
  return 2 * residual + 2 * setup.minor_delta - setup.major_delta;
}

BresenhamStepRange bresenham_steps_all(const BresenhamSetup& setup) {
  return {0, setup.major_delta};
}

namespace {

// Steps i in [0, major_delta] whose coordinate major0 + major_step·i lies in
// [low, high].
BresenhamStepRange steps_on_major_axis(const BresenhamSetup& setup, int64_t low, int64_t high) {
  int64_t first = setup.major_step > 0 ? low - setup.major0 : setup.major0 - high;
  int64_t last = setup.major_step > 0 ? high - setup.major0 : setup.major0 - low;
  return {std::max<int64_t>(first, 0), std::min(last, setup.major_delta)};
}

// The first step in [first, last] whose minor offset is >= target (last + 1
// if none). The offset never decreases along the walk, so bisection works.
int64_t first_step_with_offset_at_least(const BresenhamSetup& setup, int64_t first, int64_t last,
                                        int64_t target) {
  int64_t low = first, high = last + 1;
  while (low < high) {
    const int64_t middle = low + (high - low) / 2;
    if (bresenham_minor_offset(setup, middle) >= target) {
      high = middle;
    } else {
      low = middle + 1;
    }
  }
  return low;
}

}  // namespace

BresenhamStepRange bresenham_steps_within(const BresenhamSetup& setup, PixelRect bounds) {
  if (bounds.empty()) return {};
  const bool x_major = setup.x_major;
  BresenhamStepRange range =
      steps_on_major_axis(setup, x_major ? bounds.x_begin : bounds.y_begin,
                          x_major ? (int64_t{bounds.x_end} - 1) : (int64_t{bounds.y_end} - 1));
  if (range.empty()) return range;
  const int64_t minor_low = x_major ? bounds.y_begin : bounds.x_begin;
  const int64_t minor_high = x_major ? (int64_t{bounds.y_end} - 1) : (int64_t{bounds.x_end} - 1);
  // The offsets (in the direction of travel) that land inside [minor_low, minor_high].
  const int64_t offset_low =
      setup.minor_step > 0 ? minor_low - setup.minor0 : setup.minor0 - minor_high;
  const int64_t offset_high =
      setup.minor_step > 0 ? minor_high - setup.minor0 : setup.minor0 - minor_low;
  const int64_t first = first_step_with_offset_at_least(setup, range.first, range.last, offset_low);
  const int64_t past_last =
      first_step_with_offset_at_least(setup, first, range.last, offset_high + 1);
  return {first, past_last - 1};
}

}  // namespace detail

std::vector<Vec2i> line_pixels_bresenham(Vec2i p0, Vec2i p1) {
  std::vector<Vec2i> pixels;
  draw_line_bresenham(p0, p1, [&](int32_t x, int32_t y) { pixels.push_back({x, y}); });
  return pixels;
}

std::vector<Vec2i> line_pixels_bresenham(Vec2i p0, Vec2i p1, PixelRect bounds) {
  std::vector<Vec2i> pixels;
  draw_line_bresenham(p0, p1, bounds, [&](int32_t x, int32_t y) { pixels.push_back({x, y}); });
  return pixels;
}

BresenhamTrace trace_line_bresenham(Vec2i p0, Vec2i p1, size_t max_steps) {
  const detail::BresenhamSetup setup = detail::setup_bresenham(p0, p1);
  BresenhamTrace trace;
  trace.start = p0;
  trace.end = p1;
  trace.x_major = setup.x_major;
  trace.major_step = static_cast<int32_t>(setup.major_step);
  trace.minor_step = static_cast<int32_t>(setup.minor_step);
  trace.major_delta = setup.major_delta;
  trace.minor_delta = setup.minor_delta;
  trace.initial_decision = detail::bresenham_decision(setup, 0, 0);
  trace.tie_threshold = setup.tie_threshold;
  detail::BresenhamStepRange range = detail::bresenham_steps_all(setup);
  if (max_steps == 0) {
    trace.truncated = true;
    return trace;
  }
  const int64_t limit = static_cast<int64_t>(std::min<size_t>(max_steps, size_t{1} << 40));
  if (range.last - range.first + 1 > limit) {
    trace.truncated = true;
    range.last = range.first + limit - 1;
  }
  trace.steps.reserve(static_cast<size_t>(range.last - range.first + 1));
  detail::walk_bresenham(setup, range, [&](int32_t x, int32_t y, int64_t decision, bool steps) {
    trace.steps.push_back({{x, y}, decision, steps});
  });
  // The last pixel of the line has no next pixel.
  if (!trace.truncated && !trace.steps.empty()) trace.steps.back().minor_stepped = false;
  return trace;
}

}  // namespace candela::raster
