// Antialiased points and lines (OpenGL 1.5 spec §3.3.3 and §3.4.4,
// GL_POINT_SMOOTH / GL_LINE_SMOOTH): the fraction of each pixel square the
// primitive's region covers, multiplied into the fragment's alpha (§3.11,
// after texturing and fog, before the per-fragment operations), and no
// fragment where it is zero.
//
// Consumes: the primitive's region in window coordinates — a point's disc
//   (centre, diameter = the point size) or a line's rectangle (the segment,
//   width = the line width, no caps) — and a span's fragments.
// Produces: the fragments whose pixel the region meets, their alpha times
//   the coverage; under multisampling, the fragments whose sample it holds.
//
// Coverage is estimated on a 4 × 4 grid of sample points in the pixel
// (the spec asks for the area, approximations allowed), so it is a
// multiple of 1/16 and the shapes' edges fall off over about one pixel.
// The set-up (pipeline.cpp) rasterizes a bounding quad a little larger
// than the region, whose fragments this step trims. Mesa differs here:
// llvmpipe draws GL_POINT_SMOOTH points aliased (an OSMesa probe of a size
// 5 point gives a 4 × 4 square of alpha 255); its smooth lines fall off
// over about a pixel too.
#pragma once

#include <cstdint>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"

namespace candela::pipeline {

struct SmoothShape {
  bool line = false;
  bool square = false;  // point: the square of side 2·radius (a multisampled
                        // point without GL_POINT_SMOOTH, §3.3.3), not the disc
  Vec2 a{}, b{};        // point: a is the centre; line: from a to b
  float radius = 0.0f;  // point: half the size; line: half the width
};

// Whether window position p lies in the shape's region (boundary included).
bool region_contains(const SmoothShape& shape, Vec2 p);

// The coverage of pixel (x, y) (the square [x, x + 1] × [y, y + 1]) in
// sixteenths.
int smooth_coverage(const SmoothShape& shape, int x, int y);

// Multiplies the alpha of the fragments of `mask` (row y from x0) by their
// coverage and returns the mask without the uncovered ones.
uint64_t apply_smooth_coverage(const SmoothShape& shape, int y, int x0, uint64_t mask,
                               SpanColors& colors);

// Multisampling (§3.3.3, §3.4.4 "multisample rasterization"): the fragments
// of `mask` whose sample at `sample` (in pixels from the pixel's
// bottom-left corner) lies in the region; alpha is left alone.
uint64_t region_sample_mask(const SmoothShape& shape, Vec2 sample, int y, int x0, uint64_t mask);

}  // namespace candela::pipeline
