#include "pipeline/smooth_coverage.hpp"

#include <bit>
#include <cmath>

namespace candela::pipeline {

int smooth_coverage(const SmoothShape& shape, int x, int y) {
  const float r2 = shape.radius * shape.radius;
  const Vec2 d = shape.b - shape.a;
  const float length_squared = d.x * d.x + d.y * d.y;
  int covered = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const Vec2 p{static_cast<float>(x) + (static_cast<float>(i) + 0.5f) * 0.25f - shape.a.x,
                   static_cast<float>(y) + (static_cast<float>(j) + 0.5f) * 0.25f - shape.a.y};
      if (!shape.line) {
        covered += p.x * p.x + p.y * p.y <= r2;
        continue;
      }
      // Along the segment: 0 ≤ p·d ≤ |d|²; across: (p × d)² ≤ r²·|d|².
      const float along = p.x * d.x + p.y * d.y;
      const float across = p.x * d.y - p.y * d.x;
      covered += along >= 0.0f && along <= length_squared && across * across <= r2 * length_squared;
    }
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

}  // namespace candela::pipeline
