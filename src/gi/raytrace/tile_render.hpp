// The image loop of the ray tracers: the image cut into 16 × 16 tiles that
// worker threads claim (core/thread_pool.hpp), each pixel given its own
// random stream (random.hpp) from (seed, pixel), so the image is the same
// for any thread count.
//
// Consumes: an image size, a thread count, a seed and the per-pixel
//   function (window x, window y, random stream) → linear RGB.
// Produces: float RGBA, row 0 at the top (window row height − 1), alpha 1;
//   NaN or infinite pixel values are replaced by 0 (and counted), so no
//   output ever holds one.
#pragma once

#include <cstdint>
#include <functional>

#include "core/image.hpp"
#include "core/vec.hpp"
#include "gi/raytrace/random.hpp"

namespace candela::gi {

using PixelFunction = std::function<Vec3(int x, int y, Random& random)>;

struct TileRenderStats {
  int64_t non_finite_pixels = 0;
};

inline constexpr int kTileSize = 16;

// The number of tiles of an image of `size`.
inline int64_t tile_count(Vec2i size) {
  if (size.x <= 0 || size.y <= 0) return 0;
  return int64_t{(size.x + kTileSize - 1) / kTileSize} * ((size.y + kTileSize - 1) / kTileSize);
}

// `tile_done` (optional) is called from the worker threads after each tile.
ImageRgbaF render_tiles(Vec2i size, int thread_count, uint32_t seed, const PixelFunction& pixel,
                        TileRenderStats* stats = nullptr,
                        const std::function<void()>& tile_done = {});

}  // namespace candela::gi
