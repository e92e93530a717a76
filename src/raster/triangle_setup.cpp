#include "raster/triangle_setup.hpp"

#include <algorithm>

namespace candela::raster {

namespace {

// Edge from `from` to `to` with the interior on the side `orientation` (+1:
// left of the directed edge, as for a counter-clockwise triangle; -1: right).
EdgeFunction make_edge(FixedPoint from, FixedPoint to, int64_t orientation) {
  EdgeFunction edge;
  edge.a = orientation * (int64_t{from.y} - to.y);
  edge.b = orientation * (int64_t{to.x} - from.x);
  edge.c = -(edge.a * from.x + edge.b * from.y);
  edge.bias = is_top_left_edge(edge.a, edge.b) ? 0 : -1;
  return edge;
}

// First pixel whose centre is >= the fixed-point coordinate, and one past the
// last pixel whose centre is <= it: pixel p's centre is p·256 + 128.
// Arithmetic shifts floor for negative values too (C++20).
int first_pixel_at_or_after(int32_t fixed) {
  return (fixed - kSubpixelScale / 2 + kSubpixelScale - 1) >> kSubpixelBits;
}
int end_pixel_at_or_before(int32_t fixed) {
  return ((fixed - kSubpixelScale / 2) >> kSubpixelBits) + 1;
}

PixelRect clamp_to_guard_band(PixelRect rect) {
  return intersect(rect, {-kGuardBandLimit, -kGuardBandLimit, kGuardBandLimit, kGuardBandLimit});
}

}  // namespace

std::optional<TriangleSetup> setup_triangle(Vec2 v0, Vec2 v1, Vec2 v2, PixelRect clip, int margin) {
  // Built in place inside the returned optional (one named return value, so
  // no copy of the ~160-byte setup); every rejection resets it.
  std::optional<TriangleSetup> result;
  TriangleSetup& setup = result.emplace();
  const std::array<Vec2, 3> input = {v0, v1, v2};
  for (int i = 0; i < 3; ++i) {
    const std::optional<int32_t> x = snap_to_fixed(input[i].x);
    const std::optional<int32_t> y = snap_to_fixed(input[i].y);
    if (!x || !y) {
      result.reset();
      return result;
    }
    setup.vertices[i] = {*x, *y};
  }
  const FixedPoint p0 = setup.vertices[0], p1 = setup.vertices[1], p2 = setup.vertices[2];

  // Bounds first: off-screen triangles are the cheapest to reject.
  const int32_t min_x = std::min({p0.x, p1.x, p2.x}), max_x = std::max({p0.x, p1.x, p2.x});
  const int32_t min_y = std::min({p0.y, p1.y, p2.y}), max_y = std::max({p0.y, p1.y, p2.y});
  const PixelRect box{
      first_pixel_at_or_after(min_x) - margin, first_pixel_at_or_after(min_y) - margin,
      end_pixel_at_or_before(max_x) + margin, end_pixel_at_or_before(max_y) + margin};
  setup.bounds = intersect(box, clamp_to_guard_band(clip));
  setup.signed_twice_area = (int64_t{p1.x} - p0.x) * (int64_t{p2.y} - p0.y) -
                            (int64_t{p2.x} - p0.x) * (int64_t{p1.y} - p0.y);
  if (setup.bounds.empty() || setup.signed_twice_area == 0) {
    result.reset();
    return result;
  }

  const int64_t orientation = setup.signed_twice_area > 0 ? 1 : -1;
  for (int i = 0; i < 3; ++i)
    setup.edges[i] =
        make_edge(setup.vertices[(i + 1) % 3], setup.vertices[(i + 2) % 3], orientation);
  setup.inverse_twice_area = 1.0 / static_cast<double>(setup.twice_area());
  constexpr int32_t kNarrowFixed = kNarrowTriangleExtent * kSubpixelScale;
  setup.narrow = max_x - min_x <= kNarrowFixed && max_y - min_y <= kNarrowFixed;
  return result;
}

}  // namespace candela::raster
