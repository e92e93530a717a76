#include "raster/dda.hpp"

namespace candela::raster {

std::vector<Vec2i> line_pixels_dda(Vec2i p0, Vec2i p1) {
  std::vector<Vec2i> pixels;
  draw_line_dda(p0, p1, [&](int32_t x, int32_t y) { pixels.push_back({x, y}); });
  return pixels;
}

}  // namespace candela::raster
