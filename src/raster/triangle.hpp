// Candela's triangle rasterizer: the one every triangle drawer uses (the GL
// pipeline, radiosity's hemicube, explain diagrams).
//
// Consumes three window-space vertex positions and a pixel rectangle;
// produces the covered pixels (as 8×8 blocks with masks, spans or pixels)
// tile by tile, plus barycentrics for interpolation. Split by concept:
//   triangle_setup.hpp        fixed point, edge functions, top-left rule, area, bounds
//   triangle_traverse.hpp     tile enumeration and hierarchical tile traversal
//   triangle_interpolate.hpp  screen-space and perspective-correct barycentrics, depth
//   triangle_trace.hpp        the same, recorded step by step for `candela explain`
// Typical use (a pipeline bins first and runs the tile loop per thread):
//   if (auto setup = setup_triangle(a, b, c, viewport); setup && !culled(*setup))
//     rasterize_triangle_spans(*setup, [&](int y, int x0, int x1) { ... });
#pragma once

#include "raster/triangle_interpolate.hpp"
#include "raster/triangle_setup.hpp"
#include "raster/triangle_trace.hpp"
#include "raster/triangle_traverse.hpp"
