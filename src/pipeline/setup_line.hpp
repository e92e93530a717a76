// Stage 5 (lines and points): set-up of lines and points as triangles for
// the one rasterizer, with their own interpolants.
//
// Consumes: window vertices of a segment (after clipping) or of a point, the
//   line width / point size, the clip rectangle.
// Produces: at most two SetupTriangles covering the fragments of the line or
//   point (two triangles sharing a diagonal: the top-left rule gives every
//   centre on it to exactly one of them).
//
// Lines (OpenGL 2.1 §3.4.1, "diamond exit"): a width-1 line covers the pixels
// whose diamond |x − x_c| + |y − y_c| < 1/2 it leaves. Like llvmpipe
// (lp_setup_line.c) we draw an x-major line as the parallelogram whose
// vertical sides pass through the endpoints and whose horizontal extent is
// one pixel (round(width) pixels for wide lines, §3.4.2), and move each end by
// half a pixel along the line where the parallelogram's edge rule and the
// diamond rule disagree about the end pixel; y-major lines likewise with x
// and y exchanged. Attributes vary along the major axis only: a(x) = a1 +
// (x − x1)·(a2 − a1)/(x2 − x1) (llvmpipe's "wide-lines formula"); colours
// perspective-correct through c/w and 1/w.
//
// Points (§3.3.1, non-antialiased, no sprites): size rounded to an integer
// (ties down, at least 1); an odd size is centred on the pixel containing
// the point, an even size on the pixel corner nearest to it; colour and depth
// are the vertex's.
#pragma once

#include <array>
#include <span>

#include "pipeline/setup.hpp"

namespace candela::pipeline {

struct LineSetupOptions {
  float width = 1.0f;
  bool flat = false;  // colour of v2 (the provoking vertex) everywhere
  // The coordinate system the diamond tests run in: GL window coordinates
  // (false) or rows counted from the top of a framebuffer of `height` rows
  // (true), which is what llvmpipe sees under OSMesa. With true, each
  // vertex's line_y (WindowVertex: computed from NDC by the y-flipped
  // viewport with a fused multiply-add, as llvmpipe's draw module does, not
  // as height − y) is used. An OSMesa probe of 3000 random width-1 lines
  // (vertices on a 1/8 pixel lattice) matched Mesa 22.3 pixel for pixel
  // 2999 times at 45 × 45 and 2997 at 96 × 96 (2838 and 2852 with height −
  // y and unfused viewport arithmetic); stippled lines 2997 and 2995.
  bool y_down = false;
  int height = 0;
};

// Appends the triangles of segment v1 → v2 to `output`; returns how many.
int setup_window_line(const WindowVertex& v1, const WindowVertex& v2,
                      const LineSetupOptions& options, raster::PixelRect clip,
                      const DepthOffset& offset, std::span<SetupTriangle, 2> output);

// The same for a point of `size` at v.
int setup_window_point(const WindowVertex& v, float size, raster::PixelRect clip,
                       const DepthOffset& offset, std::span<SetupTriangle, 2> output);

}  // namespace candela::pipeline
