// Step-by-step record of triangle rasterization, for `candela explain`.
//
// Consumes three window-space vertices and a pixel rectangle, exactly as
// setup_triangle does. Produces the setup (or its absence) and, in traversal
// order, every region the real traversal tested — each tile's part of the
// bounding box, then its 8×8 blocks — with the corner-test verdict and the
// covered pixels of each block. It runs the same setup_triangle and
// rasterize_tile_blocks as the pipeline, through their observer hook, so the
// picture shows the real algorithm. (Spans and pixels of narrow triangles take
// a row-wise shortcut that yields the same pixels; tests check the equality.)
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/vec.hpp"
#include "raster/triangle_setup.hpp"
#include "raster/triangle_traverse.hpp"

namespace candela::raster {

struct TraversalStep {
  enum class Level : uint8_t { kTile, kBlock };
  Level level = Level::kTile;
  TileCoord tile;
  PixelRect region;  // the pixels tested (clipped to setup.bounds)
  RegionTest result = RegionTest::kOutside;
  uint64_t covered = 0;  // blocks: coverage mask (bit 8·r + c = pixel (x0 + c, y0 + r) of the
                         // 8-aligned block holding region); tiles: 0
};

struct TriangleTrace {
  std::optional<TriangleSetup> setup;  // std::nullopt: rejected (see setup_triangle)
  std::vector<TraversalStep> steps;
  int64_t covered_pixels = 0;
};

TriangleTrace trace_triangle(Vec2 v0, Vec2 v1, Vec2 v2, PixelRect clip);

}  // namespace candela::raster
