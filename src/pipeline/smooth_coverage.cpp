#include "pipeline/smooth_coverage.hpp"

#include <bit>
#include <cmath>

namespace candela::pipeline {

bool region_contains(const SmoothShape& shape, Vec2 p) {
  const Vec2 q{p.x - shape.a.x, p.y - shape.a.y};
  if (!shape.line) {
    if (shape.square) return std::abs(q.x) <= shape.radius && std::abs(q.y) <= shape.radius;
    return q.x * q.x + q.y * q.y <= shape.radius * shape.radius;
  }
  // Along the segment: 0 ≤ q·d ≤ |d|²; across: (q × d)² ≤ r²·|d|².
  const Vec2 d = shape.b - shape.a;
  const float length_squared = d.x * d.x + d.y * d.y;
  const float along = q.x * d.x + q.y * d.y;
  const float across = q.x * d.y - q.y * d.x;
  return along >= 0.0f && along <= length_squared &&
         across * across <= shape.radius * shape.radius * length_squared;
}

namespace {

// The 4 × 4 sub-samples of pixel (x, y) inside the triangle, from its
// integer edge functions: sub-sample (i, j) lies (64·i − 96, 64·j − 96)
// fixed-point units from the centre.
int triangle_coverage(const std::array<raster::EdgeFunction, 3>& edges, int x, int y) {
  std::array<int64_t, 3> centre{};
  for (size_t k = 0; k < 3; ++k) centre[k] = edges[k].at_pixel_centre(x, y) + edges[k].bias;
  int covered = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int64_t dx = 64 * i - 96, dy = 64 * j - 96;
      bool inside = true;
      for (size_t k = 0; k < 3; ++k)
        inside = inside && centre[k] + edges[k].a * dx + edges[k].b * dy >= 0;
      covered += inside;
    }
  return covered;
}

}  // namespace

SmoothShape widen_for_polygon_smooth(raster::TriangleSetup& setup) {
  SmoothShape shape;
  shape.triangle = true;
  shape.edges = setup.edges;
  for (raster::EdgeFunction& edge : setup.edges)
    edge.c += (std::abs(edge.a) + std::abs(edge.b)) * (raster::kSubpixelScale / 2);
  return shape;
}

int smooth_coverage(const SmoothShape& shape, int x, int y) {
  if (shape.triangle) return triangle_coverage(shape.edges, x, y);
  int covered = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      covered +=
          region_contains(shape, {static_cast<float>(x) + (static_cast<float>(i) + 0.5f) * 0.25f,
                                  static_cast<float>(y) + (static_cast<float>(j) + 0.5f) * 0.25f});
  return covered;
}

uint64_t apply_smooth_coverage(const SmoothShape& shape, int y, int x0, uint64_t mask,
                               SpanColors& colors) {
  uint64_t kept = 0;
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    const int covered = smooth_coverage(shape, x0 + i, y);
    if (covered == 0) continue;
    kept |= uint64_t{1} << i;
    colors.a[static_cast<size_t>(i)] *= static_cast<float>(covered) * (1.0f / 16.0f);
  }
  return kept;
}

uint64_t region_sample_mask(const SmoothShape& shape, Vec2 sample, int y, int x0, uint64_t mask) {
  uint64_t kept = 0;
  for (uint64_t bits = mask; bits != 0; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    if (region_contains(shape,
                        {static_cast<float>(x0 + i) + sample.x, static_cast<float>(y) + sample.y}))
      kept |= uint64_t{1} << i;
  }
  return kept;
}

}  // namespace candela::pipeline
