#include "pipeline/setup_line.hpp"

#include <algorithm>
#include <cmath>

namespace candela::pipeline {
namespace {

// Window coordinates to 1/256-pixel fixed point, rounding half away from
// zero (util_iround in Mesa).
int32_t snap(float value) {
  return static_cast<int32_t>(std::lround(static_cast<double>(value) * raster::kSubpixelScale));
}

bool non_negative(float value) {
  return value >= 0.0f;
}

float fraction(float value) {
  return value - std::floor(value);
}

// Where each end of the line is moved along the major axis (in pixels).
struct EndShift {
  float start_major = 0, start_minor = 0, end_major = 0, end_minor = 0;
};

// The diamond-exit decisions for an x-major line from (x1, y1) to (x2, y2) in
// the rasterizer's y-down space, and the shifts that make the
// parallelogram's edges agree with them. d = p1 − p2.
EndShift x_major_shift(float x1, float y1, float x2, float y2, float dx, float dy) {
  const float slope = dy / dx;
  const float x1_offset = x1 - std::floor(x1) - 0.5f, y1_offset = y1 - std::floor(y1) - 0.5f;
  const float x2_offset = x2 - std::floor(x2) - 0.5f;
  float y2_offset = y2 - std::floor(y2) - 0.5f;
  if (y2_offset == -0.5f && dy < 0.0f) y2_offset = 0.5f;

  bool draw_start;  // the start pixel's diamond is left by the line
  if (std::abs(x1_offset) + std::abs(y1_offset) < 0.5f)
    draw_start = true;  // NOLINT(bugprone-branch-clone): the cases as the rule lists them
  else if (non_negative(x1_offset) == non_negative(-dx))
    draw_start = false;
  else if (non_negative(-y1_offset) != non_negative(dy))
    draw_start = true;
  else {
    const float crossing = fraction(y1) + x1_offset * slope;
    draw_start = crossing < 1.0f && crossing > 0.0f;
  }
  bool draw_end;
  if (std::abs(x2_offset) + std::abs(y2_offset) < 0.5f)
    draw_end = false;  // NOLINT(bugprone-branch-clone): the cases as the rule lists them
  else if (non_negative(x2_offset) != non_negative(-dx))
    draw_end = false;
  else if (non_negative(-y2_offset) == non_negative(dy))
    draw_end = true;
  else {
    const float crossing = fraction(y2) + x2_offset * slope;
    draw_end = crossing < 1.0f && crossing > 0.0f;
  }

  EndShift shift;
  // The parallelogram is built from the left endpoint to the right one; its
  // vertical edges own the centres on the left edge only.
  if (dx < 0.0f) {  // p1 is the left end: its edge owns centres on it
    const bool start_covered = x1_offset <= 0.0f;
    if (start_covered != draw_start) shift.start_major = -x1_offset - 0.5f;
    const bool end_covered = x2_offset > 0.0f;
    if (end_covered != draw_end) shift.end_major = -x2_offset - 0.5f;
  } else {  // p1 is the right end
    const bool start_covered = x1_offset > 0.0f;
    if (start_covered != draw_start) shift.start_major = -x1_offset + 0.5f;
    const bool end_covered = x2_offset <= 0.0f;
    if (end_covered != draw_end) shift.end_major = -x2_offset + 0.5f;
  }
  shift.start_minor = shift.start_major * slope;
  shift.end_minor = shift.end_major * slope;
  return shift;
}

// The same for a y-major line (bottom_edge_rule: the rasterizer owns
// centres on the lower horizontal edge in its y-down space when `bottom`).
EndShift y_major_shift(float x1, float y1, float x2, float y2, float dx, float dy, bool bottom) {
  const float slope = dx / dy;
  const float x1_offset = x1 - std::floor(x1) - 0.5f, y1_offset = y1 - std::floor(y1) - 0.5f;
  const float y2_offset = y2 - std::floor(y2) - 0.5f;
  float x2_offset = x2 - std::floor(x2) - 0.5f;
  if (x2_offset == -0.5f && dx < 0.0f) x2_offset = 0.5f;

  bool draw_start;
  if (std::abs(x1_offset) + std::abs(y1_offset) < 0.5f)
    draw_start = true;  // NOLINT(bugprone-branch-clone): the cases as the rule lists them
  else if (non_negative(-y1_offset) == non_negative(dy))
    draw_start = false;
  else if (non_negative(x1_offset) != non_negative(-dx))
    draw_start = true;
  else {
    const float crossing = fraction(x1) + y1_offset * slope;
    draw_start = crossing < 1.0f && crossing > 0.0f;
  }
  bool draw_end;
  if (std::abs(x2_offset) + std::abs(y2_offset) < 0.5f)
    draw_end = false;  // NOLINT(bugprone-branch-clone): the cases as the rule lists them
  else if (non_negative(-y2_offset) != non_negative(dy))
    draw_end = false;
  else if (non_negative(x2_offset) == non_negative(-dx))
    draw_end = true;
  else {
    const float crossing = fraction(x2) + y2_offset * slope;
    draw_end = crossing < 1.0f && crossing >= 0.0f;
  }

  EndShift shift;
  if (dy > 0.0f) {  // p1 below p2 in y-down space: p2 is the upper end
    const bool start_covered = bottom ? y1_offset >= 0.0f : y1_offset > 0.0f;
    const bool end_covered = bottom ? y2_offset < 0.0f : y2_offset <= 0.0f;
    if (start_covered != draw_start) shift.start_major = -y1_offset + 0.5f;
    if (end_covered != draw_end) shift.end_major = -y2_offset + 0.5f;
  } else {
    const bool start_covered = bottom ? y1_offset < 0.0f : y1_offset <= 0.0f;
    const bool end_covered = bottom ? y2_offset >= 0.0f : y2_offset > 0.0f;
    if (start_covered != draw_start) shift.start_major = -y1_offset - 0.5f;
    if (end_covered != draw_end) shift.end_major = -y2_offset - 0.5f;
  }
  shift.start_minor = shift.start_major * slope;
  shift.end_minor = shift.end_major * slope;
  return shift;
}

// Interpolants of a segment: linear along the major axis from p1 to p2.
PlaneGradient line_plane(Vec2d p1, Vec2d p2, bool x_major, double a1, double a2) {
  PlaneGradient g;
  if (x_major) {
    g.dx = (a2 - a1) / (p2.x - p1.x);
    g.origin = a1 + g.dx * (0.5 - p1.x);
  } else {
    g.dy = (a2 - a1) / (p2.y - p1.y);
    g.origin = a1 + g.dy * (0.5 - p1.y);
  }
  return g;
}

// Sets up the quad q[0..3] (window coordinates) as the triangles (q0, q1,
// q2) and (q0, q2, q3) sharing interpolants `shared`; each centre on the
// diagonal goes to one of them.
int emit_quad(const std::array<Vec2, 4>& q, raster::PixelRect clip, const SetupTriangle& shared,
              std::span<SetupTriangle, 2> output) {
  int count = 0;
  for (const auto& c : {std::array<size_t, 3>{0, 1, 2}, std::array<size_t, 3>{0, 2, 3}}) {
    std::optional<raster::TriangleSetup> edges =
        raster::setup_triangle(q[c[0]], q[c[1]], q[c[2]], clip);
    if (!edges) continue;
    SetupTriangle& t = output[static_cast<size_t>(count++)];
    t = shared;
    t.edges = *edges;
  }
  return count;
}

}  // namespace

int setup_window_line(const WindowVertex& v1, const WindowVertex& v2,
                      const LineSetupOptions& options, raster::PixelRect clip,
                      const DepthOffset& offset, std::span<SetupTriangle, 2> output) {
  const auto in_band = [](float v) {
    return v <= raster::kGuardBandPixels && v >= -raster::kGuardBandPixels;  // NaN fails
  };
  if (!in_band(v1.x) || !in_band(v1.y) || !in_band(v2.x) || !in_band(v2.y)) return 0;
  // The vertices' own line-space y (computed from NDC as llvmpipe does),
  // not height − y: the two round differently.
  const float y1 = options.y_down ? v1.line_y : v1.y, y2 = options.y_down ? v2.line_y : v2.y;
  const float x1 = v1.x, x2 = v2.x;
  const float dx = x1 - x2, dy = y1 - y2;
  if (!(dx * dx + dy * dy > 0.0f) || !std::isfinite(dx * dx + dy * dy)) return 0;
  const bool x_major = std::abs(dx) >= std::abs(dy);
  // Widths beyond 1024 pixels (and NaN) are clamped; GL's range is smaller.
  const float width = std::clamp(options.width > 1.0f ? options.width : 1.0f, 1.0f, 1024.0f);
  const int32_t half_width = static_cast<int32_t>(std::lround(width)) * raster::kSubpixelScale / 2;
  const EndShift s = x_major ? x_major_shift(x1, y1, x2, y2, dx, dy)
                             : y_major_shift(x1, y1, x2, y2, dx, dy, options.y_down);
  // Ends in fixed point, then the four corners.
  std::array<int32_t, 2> major{}, minor{};
  if (x_major) {
    major = {snap(x1 + s.start_major), snap(x2 + s.end_major)};
    minor = {snap(y1 + s.start_minor), snap(y2 + s.end_minor)};
  } else {
    major = {snap(y1 + s.start_major), snap(y2 + s.end_major)};
    minor = {snap(x1 + s.start_minor), snap(x2 + s.end_minor)};
  }
  std::array<Vec2, 4> quad;
  const std::array<int, 4> end{0, 1, 1, 0};
  const std::array<int32_t, 4> side{-half_width, -half_width, half_width, half_width};
  for (size_t i = 0; i < 4; ++i) {
    const auto e = static_cast<size_t>(end[i]);
    const float a = static_cast<float>(major[e]) / raster::kSubpixelScale;
    const float b = static_cast<float>(minor[e] + side[i]) / raster::kSubpixelScale;
    const float x = x_major ? a : b, y = x_major ? b : a;
    quad[i] = {x, options.y_down ? static_cast<float>(options.height) - y : y};
  }

  SetupTriangle shared;
  const Vec2d p1{v1.x, v1.y}, p2{v2.x, v2.y};
  const PlaneGradient z = line_plane(p1, p2, x_major, v1.z, v2.z);
  shared.z_origin = z.origin;
  shared.z_dx = z.dx;
  shared.z_dy = z.dy;
  if (offset.enabled) shared.z_origin += offset.units;  // m = 0 along a line
  shared.inverse_w = to_float_plane(line_plane(p1, p2, x_major, v1.inverse_w, v2.inverse_w));
  shared.fog_over_w =
      to_float_plane(line_plane(p1, p2, x_major, v1.fog * v1.inverse_w, v2.fog * v2.inverse_w));
  if (options.flat) {
    for (int k = 0; k < 4; ++k)
      shared.color_over_w[static_cast<size_t>(k)] = constant_plane(v2.color[k]);
  } else {
    for (int k = 0; k < 4; ++k)
      shared.color_over_w[static_cast<size_t>(k)] = to_float_plane(
          line_plane(p1, p2, x_major, v1.color[k] * v1.inverse_w, v2.color[k] * v2.inverse_w));
  }
  return emit_quad(quad, clip, shared, output);
}

int setup_window_point(const WindowVertex& v, float size, raster::PixelRect clip,
                       const DepthOffset& offset, std::span<SetupTriangle, 2> output) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::abs(v.x) > raster::kGuardBandPixels ||
      std::abs(v.y) > raster::kGuardBandPixels)
    return 0;
  const float clamped_size = std::isfinite(size) ? std::min(size, 8192.0f) : 1.0f;
  const int width =
      std::max(1, (snap(clamped_size) + raster::kSubpixelScale / 2 - 1) >> raster::kSubpixelBits);
  const int32_t fx = snap(v.x), fy = snap(v.y);
  int x0, y0;
  if (width % 2 == 1) {
    x0 = (fx >> raster::kSubpixelBits) - (width - 1) / 2;
    y0 = (fy >> raster::kSubpixelBits) - (width - 1) / 2;
  } else {
    x0 = ((fx + raster::kSubpixelScale / 2) >> raster::kSubpixelBits) - width / 2;
    y0 = ((fy + raster::kSubpixelScale / 2) >> raster::kSubpixelBits) - width / 2;
  }
  const auto fx0 = static_cast<float>(x0), fy0 = static_cast<float>(y0);
  const auto fx1 = static_cast<float>(x0 + width), fy1 = static_cast<float>(y0 + width);
  SetupTriangle shared;
  shared.z_origin = v.z + (offset.enabled ? offset.units : 0.0f);
  shared.inverse_w = constant_plane(1.0f);
  shared.fog_over_w = constant_plane(v.fog);
  for (int k = 0; k < 4; ++k)
    shared.color_over_w[static_cast<size_t>(k)] = constant_plane(v.color[k]);
  // Corners on pixel boundaries: no centre lies on an edge, any rule will do.
  return emit_quad({Vec2{fx0, fy0}, Vec2{fx1, fy0}, Vec2{fx1, fy1}, Vec2{fx0, fy1}}, clip, shared,
                   output);
}

}  // namespace candela::pipeline
