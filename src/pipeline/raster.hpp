// Stage 7: rasterization of a binned scene.
//
// Consumes: a Scene (bin.hpp) and the framebuffer it was built for.
// Produces: for each occupied tile, in parallel over tiles, the covered spans
//   of each of its primitives in submission order (raster/triangle_traverse.hpp),
//   handed to the primitive's fragment stage (fragment.hpp). A tile is
//   processed by one thread and writes only its own pixels, so the image is
//   the same for any number of threads.
#pragma once

#include "core/thread_pool.hpp"
#include "pipeline/bin.hpp"
#include "pipeline/framebuffer.hpp"

namespace candela::pipeline {

void rasterize_tile(const Scene& scene, int tile_index, Framebuffer& framebuffer);

void rasterize_scene(const Scene& scene, Framebuffer& framebuffer, ThreadPool& pool);

}  // namespace candela::pipeline
