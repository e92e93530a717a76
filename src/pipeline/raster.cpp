#include "pipeline/raster.hpp"

#include <cmath>

#include "pipeline/fragment_ops.hpp"
#include "pipeline/multisample.hpp"

namespace candela::pipeline {
namespace {

SpanExtras extras_of(const Scene& scene, const SetupTriangle& triangle) {
  SpanExtras extras;
  if (triangle.texture != kNoTexture) extras.textured = &scene.textured_triangle(triangle.texture);
  if (triangle.smooth != kNoSmooth) extras.smooth = &scene.smooth_shape(triangle.smooth);
  return extras;
}

// A triangle lit per fragment (fragment_phong.hpp). Out of line, so that the
// loop of rasterize_tile compiles as it does without Phong shading.
[[gnu::noinline]] void rasterize_phong_triangle(const Scene& scene, const SetupTriangle& triangle,
                                                const FragmentState& state, raster::TileCoord tile,
                                                Framebuffer& framebuffer) {
  const PhongTriangle& phong = scene.phong_triangle(triangle.phong);
  const PhongLighting& lighting = scene.phong_lighting(phong.lighting);
  const SpanExtras extras = extras_of(scene, triangle);
  raster::rasterize_tile_spans(triangle.edges, tile, [&](int y, int x0, int x1) {
    state.phong_span(triangle, phong, lighting, extras, state, framebuffer, y, x0, x1);
  });
}

// A pixel rectangle (pixel_image.hpp), its colours fetched per fragment.
[[gnu::noinline]] void rasterize_image_triangle(const Scene& scene, const SetupTriangle& triangle,
                                                const FragmentState& state, raster::TileCoord tile,
                                                Framebuffer& framebuffer) {
  const PixelImage& image = scene.image(triangle.image);
  raster::rasterize_tile_spans(triangle.edges, tile, [&](int y, int x0, int x1) {
    image_span(triangle, image, state, framebuffer, y, x0, x1);
  });
}

// A textured triangle (fragment_texture.hpp) or an antialiased point or line
// (smooth_coverage.hpp), with its side data.
[[gnu::noinline]] void rasterize_triangle_with_extras(const Scene& scene,
                                                      const SetupTriangle& triangle,
                                                      const FragmentState& state,
                                                      raster::TileCoord tile,
                                                      Framebuffer& framebuffer) {
  const SpanExtras extras = extras_of(scene, triangle);
  raster::rasterize_tile_spans(triangle.edges, tile, [&](int y, int x0, int x1) {
    state.extras_span(triangle, extras, state, framebuffer, y, x0, x1);
  });
}

// One triangle's spans inside `tile`, through its fragment stage.
void rasterize_triangle_in_tile(const Scene& scene, const SetupTriangle& triangle,
                                raster::TileCoord tile, Framebuffer& framebuffer) {
  const FragmentState& state = scene.state(triangle.state);
  // Any of the side arrays is used (the "none" values are all ones).
  if ((triangle.phong & triangle.image & triangle.texture & triangle.smooth) != kNoPhong)
      [[unlikely]] {
    if (triangle.phong != kNoPhong)
      rasterize_phong_triangle(scene, triangle, state, tile, framebuffer);
    else if (triangle.image != kNoImage)
      rasterize_image_triangle(scene, triangle, state, tile, framebuffer);
    else
      rasterize_triangle_with_extras(scene, triangle, state, tile, framebuffer);
    return;
  }
  raster::rasterize_tile_spans(triangle.edges, tile, [&](int y, int x0, int x1) {
    state.triangle_span(triangle, state, framebuffer, y, x0, x1);
  });
}

// A copy of `triangle` moved so that its pixel-centre tests fall on the
// sample at `offset` (fixed point, from the pixel centre): each edge
// function and the depth plane take their values at the sample; colours
// and the side arrays' planes stay at the centre (shading once per pixel).
SetupTriangle at_sample(const SetupTriangle& triangle, raster::FixedPoint offset, int sample) {
  SetupTriangle moved = triangle;
  for (raster::EdgeFunction& edge : moved.edges.edges)
    edge.c += edge.a * offset.x + edge.b * offset.y;
  for (raster::FixedPoint& v : moved.edges.vertices) v.x -= offset.x, v.y -= offset.y;
  const double dx = offset.x / double{raster::kSubpixelScale};
  const double dy = offset.y / double{raster::kSubpixelScale};
  moved.z_origin += moved.z_dx * dx + moved.z_dy * dy;
  moved.sample = static_cast<uint8_t>(sample);
  return moved;
}

// Sample s's view of the framebuffer: sample 0 draws into the framebuffer's
// own depth and stencil with its colour pointed at the sample's.
Framebuffer& sample_target(Framebuffer& sample0, int s) {
  return s == 0 ? sample0 : sample0.samples->extra(s);
}

// Every sample of the tile, then the tile's resolve.
void rasterize_tile_samples(const Scene& scene, int tile_index, Framebuffer& sample0,
                            const ColorTarget& resolved) {
  const raster::TileCoord tile{tile_index % scene.tiles_x(), tile_index / scene.tiles_x()};
  const SampleBuffers& buffers = *sample0.samples;
  const std::span<const Vec2> positions = sample_positions(buffers.samples());
  for (int s = 0; s < buffers.samples(); ++s) {
    const Vec2 p = positions[static_cast<size_t>(s)];
    const raster::FixedPoint offset{
        static_cast<int32_t>(std::lround((p.x - 0.5f) * raster::kSubpixelScale)),
        static_cast<int32_t>(std::lround((p.y - 0.5f) * raster::kSubpixelScale))};
    Framebuffer& target = sample_target(sample0, s);
    for (uint32_t index : scene.bin(tile_index)) {
      const SetupTriangle& triangle = scene.triangle(index);
      const FragmentState& state = scene.state(triangle.state);
      if ((state.sample_mask >> s & 1u) == 0) continue;
      const SetupTriangle moved =
          at_sample(triangle, state.multisample ? offset : raster::FixedPoint{}, s);
      rasterize_triangle_in_tile(scene, moved, tile, target);
    }
  }
  const raster::PixelRect rect{tile.x * raster::kTileSize, tile.y * raster::kTileSize,
                               (tile.x + 1) * raster::kTileSize, (tile.y + 1) * raster::kTileSize};
  resolve_samples(buffers, resolved, rect);
}

void rasterize_scene_multisample(const Scene& scene, Framebuffer& framebuffer, ThreadPool& pool) {
  const std::vector<int>& tiles = scene.occupied_tiles();
  // Sample 0 is the framebuffer with its colour pointed at the sample's.
  const ColorTarget resolved = framebuffer.color;
  framebuffer.color = framebuffer.samples->color(0);
  pool.parallel_for(static_cast<int64_t>(tiles.size()), [&](int64_t i) {
    rasterize_tile_samples(scene, tiles[static_cast<size_t>(i)], framebuffer, resolved);
  });
  framebuffer.color = resolved;
}

}  // namespace

void rasterize_tile(const Scene& scene, int tile_index, Framebuffer& framebuffer) {
  const raster::TileCoord tile{tile_index % scene.tiles_x(), tile_index / scene.tiles_x()};
  for (uint32_t index : scene.bin(tile_index))
    rasterize_triangle_in_tile(scene, scene.triangle(index), tile, framebuffer);
}

void rasterize_scene(const Scene& scene, Framebuffer& framebuffer, ThreadPool& pool) {
  const std::vector<int>& tiles = scene.occupied_tiles();
  if (tiles.empty()) return;
  if (framebuffer.samples != nullptr && framebuffer.samples->active()) {
    rasterize_scene_multisample(scene, framebuffer, pool);
    return;
  }
  if (pool.thread_count() == 1 || tiles.size() == 1) {
    for (int tile : tiles) rasterize_tile(scene, tile, framebuffer);
    return;
  }
  pool.parallel_for(static_cast<int64_t>(tiles.size()), [&](int64_t i) {
    rasterize_tile(scene, tiles[static_cast<size_t>(i)], framebuffer);
  });
}

}  // namespace candela::pipeline
