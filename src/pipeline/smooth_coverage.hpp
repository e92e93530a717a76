// Antialiased points, lines and polygons (OpenGL 1.5 spec §3.3.3, §3.4.4,
// §3.5.6: GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH): the fraction of each pixel square
// the primitive's region covers, multiplied into the fragment's alpha (§3.11, after texturing and
// fog, before the per-fragment operations), and no fragment where it is zero.
//
// Consumes: the primitive's region in window coordinates — a point's disc
//   (centre, diameter = the point size), a line's rectangle (the segment,
//   width = the line width, no caps) or a polygon's triangle — and a span's
//   fragments.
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
// over about a pixel too, and it draws GL_POLYGON_SMOOTH polygons aliased
// (OSMesa probe).
#pragma once

#include <array>
#include <cstdint>

#include "core/vec.hpp"
#include "pipeline/framebuffer.hpp"
#include "raster/triangle_setup.hpp"

namespace candela::pipeline {

struct SmoothShape {
  bool line = false;
  bool square = false;  // point: the square of side 2·radius (a multisampled
                        // point without GL_POINT_SMOOTH, §3.3.3), not the disc
  Vec2 a{}, b{};        // point: a is the centre; line: from a to b
  float radius = 0.0f;  // point: half the size; line: half the width
  // GL_POLYGON_SMOOTH (§3.5.6): a filled triangle, its exact fixed-point
  // edge functions (raster/triangle_setup.hpp) before the set-up widened
  // them to reach every pixel it touches. Sub-samples on an edge follow the
  // top-left rule, so triangles sharing an edge split each pixel's 16
  // sub-samples between them exactly.
  bool triangle = false;
  std::array<raster::EdgeFunction, 3> edges{};
};

// Whether window position p lies in the shape's region (boundary included).
bool region_contains(const SmoothShape& shape, Vec2 p);

// The coverage of pixel (x, y) (the square [x, x + 1] × [y, y + 1]) in
// sixteenths.
int smooth_coverage(const SmoothShape& shape, int x, int y);

// Widens a filled triangle's set-up so that it reaches every pixel the
// triangle touches (each edge moved out by half a pixel in x and in y; the
// set-up's box was grown by a pixel already, its margin), and returns the
// shape of its exact edges.
SmoothShape widen_for_polygon_smooth(raster::TriangleSetup& setup);

// Multiplies the alpha of the fragments of `mask` (row y from x0) by their
// coverage and returns the mask without the uncovered ones.
uint64_t apply_smooth_coverage(const SmoothShape& shape, int y, int x0, uint64_t mask,
                               SpanColors& colors);

// Multisampling (§3.3.3, §3.4.4 "multisample rasterization"): the fragments
// of `mask` whose sample at `sample` (in pixels from the pixel's
// bottom-left corner) lies in the region; alpha is left alone.
uint64_t region_sample_mask(const SmoothShape& shape, Vec2 sample, int y, int x0, uint64_t mask);

}  // namespace candela::pipeline
