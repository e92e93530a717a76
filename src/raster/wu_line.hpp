// Xiaolin Wu's antialiased line (X. Wu, "An efficient antialiasing
// technique", SIGGRAPH 1991): per column (row) of the major axis, the line's
// intensity is split between the two pixels nearest the true line in
// proportion to their closeness, so the intensity-weighted centre of the pair
// lies exactly on the line.
//
// Consumes: float endpoints in window coordinates (pixel (x, y) covers
//   [x, x+1) × [y, y+1), its centre is (x + 0.5, y + 0.5)) and PixelRect.
// Produces: visitor(int32_t x, int32_t y, float coverage) with coverage in
//   (0, 1], in order of increasing major coordinate, only for pixels inside
//   bounds; the walk covers at most the bounds' extent on the major axis.
//
// Details that the tests pin down (tests/raster/wu_line_test.cpp):
// - Major axis x when |dx| >= |dy|. The true line is sampled at each column
//   centre; a column's weight is the length of the segment's major-axis
//   extent inside that column: 1 in the interior, the covered fraction at the
//   two end columns (Wu's "xgap"), the whole length when both ends share a
//   column. So the coverage of a line sums to its major-axis extent.
// - Endpoints are canonicalised (smaller major coordinate first), so the
//   samples do not depend on the direction of the segment.
// - NaN or infinite endpoints draw nothing; so does a zero-length segment.
//   Huge finite endpoints (1e30) are clipped in double precision before any
//   conversion to integers.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"
#include "raster/pixel_rect.hpp"

namespace candela::raster {

namespace detail {

// The line in major/minor form, shifted so pixel centres are at integers.
struct WuSetup {
  bool x_major = true;
  double major0 = 0, minor0 = 0, major1 = 0;   // major0 <= major1
  double gradient = 0;                         // d minor / d major
  int64_t first_column = 0, last_column = -1;  // major pixel indices, clipped
  double minor_low = 0, minor_high = -1;       // bounds on the minor axis
};

WuSetup setup_wu_line(Vec2 p0, Vec2 p1, PixelRect bounds);

}  // namespace detail

template <class Visitor>
void draw_line_wu(Vec2 p0, Vec2 p1, PixelRect bounds, Visitor&& visitor) {
  const detail::WuSetup setup = detail::setup_wu_line(p0, p1, bounds);
  const auto emit = [&](int64_t major, int64_t minor, double coverage) {
    const auto minor_value = static_cast<double>(minor);
    if (!(coverage > 0.0) || minor_value < setup.minor_low || minor_value > setup.minor_high)
      return;
    const auto a = static_cast<int32_t>(major);
    const auto b = static_cast<int32_t>(minor);
    const auto c = static_cast<float>(coverage < 1.0 ? coverage : 1.0);
    if (setup.x_major) {
      visitor(a, b, c);
    } else {
      visitor(b, a, c);
    }
  };
  for (int64_t column = setup.first_column; column <= setup.last_column; ++column) {
    const double centre = static_cast<double>(column);
    const double weight =
        std::fmin(setup.major1, centre + 0.5) - std::fmax(setup.major0, centre - 0.5);
    if (!(weight > 0.0)) continue;
    const double minor = setup.minor0 + setup.gradient * (centre - setup.major0);
    // Skip columns whose pair of pixels is off the bounds before converting.
    if (!(minor >= setup.minor_low - 1.0 && minor < setup.minor_high + 1.0)) continue;
    const double below = std::floor(minor);
    const double fraction = minor - below;
    const auto row = static_cast<int64_t>(below);
    emit(column, row, weight * (1.0 - fraction));
    emit(column, row + 1, weight * fraction);
  }
}

struct WuSample {
  int32_t x = 0, y = 0;
  float coverage = 0;
  friend bool operator==(WuSample, WuSample) = default;
};

// The samples of draw_line_wu as a list, for tests and `candela explain`.
std::vector<WuSample> line_samples_wu(Vec2 p0, Vec2 p1, PixelRect bounds);

}  // namespace candela::raster
