// PixelBounds: an inclusive rectangle of pixel indices (window coordinates,
// pixel (x, y) covers [x, x+1) × [y, y+1)). Line drawers take one so that a
// caller can bound drawing to the viewport or scissor box without walking
// off-screen pixels. Consumed by bresenham.hpp and wu_line.hpp.
#pragma once

#include <cstdint>

namespace candela::raster {

struct PixelBounds {
  int32_t x_min = 0, y_min = 0;
  int32_t x_max = -1, y_max = -1;  // inclusive; min > max means empty

  constexpr bool empty() const { return x_min > x_max || y_min > y_max; }
  constexpr bool contains(int64_t x, int64_t y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
  friend constexpr bool operator==(PixelBounds, PixelBounds) = default;
};

// The bounds of a width × height image or viewport: [0, width−1] × [0, height−1].
constexpr PixelBounds pixel_bounds_of_size(int32_t width, int32_t height) {
  return {0, 0, width - 1, height - 1};
}

}  // namespace candela::raster
