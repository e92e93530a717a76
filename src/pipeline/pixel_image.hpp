// A pixel rectangle for Pipeline::draw_image: the colour image of
// glDrawPixels or glCopyPixels placed in window space, each fragment taking
// the colour of the image pixel that covers its centre (spec §3.6.4:
// "Final Conversion" and the zoomed rectangles of §3.6.5).
//
// Consumes: the image's colours and the mapping of window columns and rows
//   to image columns and rows, which the GL front end computes from the
//   raster position and glPixelZoom (gl/api_draw_pixels.cpp), so that this
//   path and the per-run quads it replaces cover exactly the same pixels.
// Produces: one set-up rectangle (two triangles) for the whole image, whose
//   spans fetch their colours here (fragment_ops.hpp image_span) and go on
//   through every per-fragment operation, fog, depth at the raster z.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/vec.hpp"

namespace candela::pipeline {

struct PixelImage {
  int width = 0, height = 0;
  // width × height colours, row j from j·width, row 0 at the bottom; the
  // memory belongs to `owner` (the GL command's unpacked image: no copy).
  const Vec4* colors = nullptr;
  std::shared_ptr<const void> owner;
  float depth = 0;  // window z of every fragment (the raster position's)
  float fog = 0;    // the fog coordinate of every fragment (the raster distance)
  // The image column covering window column x0 + k is columns[k] (−1: none),
  // the image row covering window row y0 + k is rows[k].
  int x0 = 0, y0 = 0;
  std::vector<int32_t> columns, rows;

  int x1() const { return x0 + static_cast<int>(columns.size()); }
  int y1() const { return y0 + static_cast<int>(rows.size()); }
};

}  // namespace candela::pipeline
