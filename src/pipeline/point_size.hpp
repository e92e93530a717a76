// The size a point is rasterized at (GL 1.4 §3.3, ARB_point_parameters):
// the derived size from glPointSize and glPointParameter, and the fade of
// points thinner than the threshold under multisampling.
//
// Consumes: the draw's PointParameters (draw_state.hpp), glPointSize's value
//   and the point's eye coordinates.
// Produces: the width the point set-up draws (setup_line.hpp rounds it for
//   aliased points) and the factor its alpha is multiplied by.
//
// The distance d is the spec's: from the eye (0, 0, 0, 1) to the vertex,
// |(x, y, z) / w| in eye coordinates. Mesa's fixed-function vertex program
// takes |z_eye| instead (probed: a point at eye (3, 0, -4) is drawn at
// size/4, not size/5) and ignores w; the two agree on the view axis, where
// tests/conformance compares them. Where a + b·d + c·d² is negative the
// spec's square root is undefined; its magnitude is used, as llvmpipe's
// reciprocal square root does; at 0 the size is +∞ and clamps to size_max.
#pragma once

#include <cmath>

#include "core/vec.hpp"
#include "pipeline/draw_state.hpp"

namespace candela::pipeline {

// clamp(size, size_min, size_max), NaN clamped to size_max (§3.3: the
// clamp applies with or without attenuation).
inline float clamp_point_size(const PointParameters& p, float size) {
  if (!(size <= p.size_max)) size = p.size_max;
  if (!(size >= p.size_min)) size = p.size_min;
  return size;
}

inline float eye_distance(const Vec4& eye) {
  const float inverse_w = eye.w != 0.0f && eye.w != 1.0f ? 1.0f / eye.w : 1.0f;
  const Vec3 position{eye.x * inverse_w, eye.y * inverse_w, eye.z * inverse_w};
  return std::sqrt(dot(position, position));
}

// derived_size = clamp(size · sqrt(1 / (a + b·d + c·d²))).
inline float derived_point_size(const PointParameters& p, float size, const Vec4& eye) {
  const float d = eye_distance(eye);
  const Vec3& k = p.attenuation;
  const float denominator = std::abs(k.x + k.y * d + k.z * d * d);
  return clamp_point_size(p, size / std::sqrt(denominator));
}

// §3.3 under multisampling: a point whose derived size is below the fade
// threshold is drawn at the threshold, its alpha scaled by
// (derived / threshold)² (the "fade", which the spec allows and Candela
// does; single-sampled points are drawn at their derived size, as llvmpipe
// draws them).
struct FadedPoint {
  float width;
  float alpha_scale;
};
inline FadedPoint fade_point(float derived, float threshold) {
  if (!(derived < threshold)) return {derived, 1.0f};
  const float ratio = derived / threshold;
  return {threshold, ratio * ratio};
}

}  // namespace candela::pipeline
