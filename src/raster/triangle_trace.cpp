#include "raster/triangle_trace.hpp"

#include <bit>

namespace candela::raster {

namespace {

// Records each tested region; block masks are filled in by the block visitor,
// which the traversal calls right after testing that block.
struct RecordingObserver {
  TileCoord tile;
  std::vector<TraversalStep>* steps;

  void region_tested(PixelRect region, RegionTest result) const {
    steps->push_back({TraversalStep::Level::kBlock, tile, region, result, 0});
  }
};

}  // namespace

TriangleTrace trace_triangle(Vec2 v0, Vec2 v1, Vec2 v2, PixelRect clip) {
  TriangleTrace trace;
  trace.setup = setup_triangle(v0, v1, v2, clip);
  if (!trace.setup) return trace;
  const TriangleSetup& setup = *trace.setup;
  for_each_tile(setup, [&](TileCoord tile) {
    const size_t first = trace.steps.size();
    rasterize_tile_blocks(
        setup, tile,
        [&](const CoverageBlock& block) {
          trace.steps.back().covered = block.mask;
          trace.covered_pixels += std::popcount(block.mask);
        },
        RecordingObserver{tile, &trace.steps});
    // The first region the traversal tests in a tile is the tile itself.
    if (trace.steps.size() > first) trace.steps[first].level = TraversalStep::Level::kTile;
  });
  return trace;
}

}  // namespace candela::raster
