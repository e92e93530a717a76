// The size a point is rasterized at (GL 1.4 §3.3, ARB_point_parameters):
// the derived size from glPointSize and glPointParameter.
//
// Consumes: the draw's PointParameters (draw_state.hpp), glPointSize's value
//   and the point's eye coordinates.
// Produces: the width the point set-up draws (setup_line.hpp rounds it for
//   aliased points).
//
// The fade: under multisampling §3.3 lets an implementation draw a point
// thinner than GL_POINT_FADE_THRESHOLD_SIZE at the threshold with its alpha
// scaled by (derived / threshold)² — "may optionally". llvmpipe does not
// (probed: a derived size of 2 under a threshold of 4 in a 4-sample
// framebuffer covers what a size-2 point covers, at full alpha), so neither
// does Candela: the threshold is state only, as in Mesa.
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

}  // namespace candela::pipeline
