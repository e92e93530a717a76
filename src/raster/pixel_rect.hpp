// PixelRect: the one rectangle of pixels that every raster/ algorithm is
// bounded by (viewport, scissor box, tile, image). Half-open:
// x_begin <= x < x_end, y_begin <= y < y_end, in window coordinates (pixel
// (x, y) covers [x, x+1) × [y, y+1)). Drawing functions take one so callers
// can bound work to the visible area without walking off-screen pixels.
#pragma once

#include <algorithm>
#include <cstdint>

namespace candela::raster {

struct PixelRect {
  int32_t x_begin = 0, y_begin = 0, x_end = 0, y_end = 0;

  constexpr bool empty() const { return x_begin >= x_end || y_begin >= y_end; }
  constexpr bool contains(int64_t x, int64_t y) const {
    return x >= x_begin && x < x_end && y >= y_begin && y < y_end;
  }
  constexpr int64_t width() const { return empty() ? 0 : int64_t{x_end} - x_begin; }
  constexpr int64_t height() const { return empty() ? 0 : int64_t{y_end} - y_begin; }
  friend constexpr bool operator==(PixelRect, PixelRect) = default;
};

// The pixels of a width × height image or viewport: [0, width) × [0, height).
constexpr PixelRect pixel_rect_of_size(int32_t width, int32_t height) {
  return {0, 0, width, height};
}

constexpr PixelRect intersect(PixelRect a, PixelRect b) {
  return {std::max(a.x_begin, b.x_begin), std::max(a.y_begin, b.y_begin),
          std::min(a.x_end, b.x_end), std::min(a.y_end, b.y_end)};
}

}  // namespace candela::raster
