#include "pipeline/raster.hpp"

#include "pipeline/fragment_ops.hpp"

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

}  // namespace

void rasterize_tile(const Scene& scene, int tile_index, Framebuffer& framebuffer) {
  const raster::TileCoord tile{tile_index % scene.tiles_x(), tile_index / scene.tiles_x()};
  for (uint32_t index : scene.bin(tile_index)) {
    const SetupTriangle& triangle = scene.triangle(index);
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
      continue;
    }
    raster::rasterize_tile_spans(triangle.edges, tile, [&](int y, int x0, int x1) {
      state.triangle_span(triangle, state, framebuffer, y, x0, x1);
    });
  }
}

void rasterize_scene(const Scene& scene, Framebuffer& framebuffer, ThreadPool& pool) {
  const std::vector<int>& tiles = scene.occupied_tiles();
  if (tiles.empty()) return;
  if (pool.thread_count() == 1 || tiles.size() == 1) {
    for (int tile : tiles) rasterize_tile(scene, tile, framebuffer);
    return;
  }
  pool.parallel_for(static_cast<int64_t>(tiles.size()), [&](int64_t i) {
    rasterize_tile(scene, tiles[static_cast<size_t>(i)], framebuffer);
  });
}

}  // namespace candela::pipeline
