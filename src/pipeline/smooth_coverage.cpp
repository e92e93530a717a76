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

int smooth_coverage(const SmoothShape& shape, int x, int y) {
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
