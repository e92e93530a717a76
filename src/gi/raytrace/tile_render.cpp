#include "gi/raytrace/tile_render.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/thread_pool.hpp"

namespace candela::gi {

ImageRgbaF render_tiles(Vec2i size, int thread_count, uint32_t seed, const PixelFunction& pixel,
                        TileRenderStats* stats, const std::function<void()>& tile_done) {
  constexpr int kTile = kTileSize;
  ImageRgbaF image(size.x, size.y);
  if (image.empty()) return image;
  const int tiles_x = (image.width() + kTile - 1) / kTile;
  const int tiles_y = (image.height() + kTile - 1) / kTile;
  std::atomic<int64_t> non_finite{0};
  ThreadPool pool(thread_count > 0 ? thread_count : default_thread_count());
  pool.parallel_for(int64_t{tiles_x} * tiles_y, [&](int64_t tile) {
    const int x0 = static_cast<int>(tile % tiles_x) * kTile;
    const int y0 = static_cast<int>(tile / tiles_x) * kTile;
    int64_t bad = 0;
    for (int y = y0; y < std::min(y0 + kTile, image.height()); ++y)
      for (int x = x0; x < std::min(x0 + kTile, image.width()); ++x) {
        Random random(seed, static_cast<uint64_t>(y) * static_cast<uint64_t>(image.width()) +
                                static_cast<uint64_t>(x));
        Vec3 c = pixel(x, y, random);
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
          c = {};
          ++bad;
        }
        image.at(x, image.height() - 1 - y) = {c, 1.0f};
      }
    non_finite += bad;
    if (tile_done) tile_done();
  });
  if (stats) stats->non_finite_pixels = non_finite.load();
  return image;
}

}  // namespace candela::gi
