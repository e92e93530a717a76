#include "raster/wu_line.hpp"

#include <algorithm>
#include <utility>

namespace candela::raster {
namespace detail {

WuSetup setup_wu_line(Vec2 p0, Vec2 p1, PixelRect bounds) {
  WuSetup setup;
  const bool finite =
      std::isfinite(p0.x) && std::isfinite(p0.y) && std::isfinite(p1.x) && std::isfinite(p1.y);
  if (!finite || bounds.empty()) return setup;
  // Shift by half a pixel so that pixel i's centre is at i on both axes.
  double x0 = double(p0.x) - 0.5, y0 = double(p0.y) - 0.5;
  double x1 = double(p1.x) - 0.5, y1 = double(p1.y) - 0.5;
  setup.x_major = std::fabs(x1 - x0) >= std::fabs(y1 - y0);
  if (!setup.x_major) {
    std::swap(x0, y0);
    std::swap(x1, y1);
  }
  if (x1 < x0) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const double length = x1 - x0;
  if (!(length > 0.0)) return setup;
  setup.major0 = x0;
  setup.minor0 = y0;
  setup.major1 = x1;
  setup.gradient = (y1 - y0) / length;
  const double major_low = setup.x_major ? bounds.x_begin : bounds.y_begin;
  const double major_high =
      setup.x_major ? (int64_t{bounds.x_end} - 1) : (int64_t{bounds.y_end} - 1);
  setup.minor_low = setup.x_major ? bounds.y_begin : bounds.x_begin;
  setup.minor_high = setup.x_major ? (int64_t{bounds.y_end} - 1) : (int64_t{bounds.x_end} - 1);
  // The columns whose span [c − 0.5, c + 0.5) the segment touches, clamped
  // to the bounds in double so that huge coordinates never reach an integer.
  const double first = std::max(std::floor(x0 + 0.5), major_low);
  const double last = std::min(std::floor(x1 + 0.5), major_high);
  if (!(first <= last)) return setup;
  setup.first_column = static_cast<int64_t>(first);
  setup.last_column = static_cast<int64_t>(last);
  return setup;
}

}  // namespace detail

std::vector<WuSample> line_samples_wu(Vec2 p0, Vec2 p1, PixelRect bounds) {
  std::vector<WuSample> samples;
  draw_line_wu(p0, p1, bounds, [&](int32_t x, int32_t y, float coverage) {
    samples.push_back({x, y, coverage});
  });
  return samples;
}

}  // namespace candela::raster
