// Stage 6: binning, llvmpipe's "scene" (lp_scene.h).
//
// Consumes: set-up triangles (and, per draw, the FragmentState they use), in
//   submission order.
// Produces: per 64×64 tile, the list of primitives whose bounding box meets
//   it and whose corner test does not reject it, in submission order. A
//   scene collects several draws (batching many small glBegin/glEnd draws)
//   until the pipeline flushes it.
//
// Memory: the vectors keep their capacity across scenes (clear(), not
// shrink), so steady-state drawing allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "pipeline/fragment.hpp"
#include "pipeline/fragment_phong.hpp"
#include "pipeline/fragment_texture.hpp"
#include "pipeline/pixel_image.hpp"
#include "pipeline/setup.hpp"
#include "pipeline/smooth_coverage.hpp"
#include "raster/triangle_traverse.hpp"

namespace candela::pipeline {

class Scene {
 public:
  // Sizes the tile grid for a framebuffer; the scene must be empty.
  // `multisample`: triangles are rasterized at sample positions up to half
  // a pixel from the centres (raster.cpp; their set-up grew their candidate
  // boxes by a pixel), so tiles are not dropped by the pixel-centre corner
  // test.
  void reset(int width, int height, bool multisample = false);
  uint32_t add_state(const FragmentState& state);
  void add_triangle(const SetupTriangle& triangle);
  // Phong shading: the draw's lighting (once per draw) and a triangle's planes,
  // kept beside the triangles so that the others stay small.
  uint32_t add_phong_lighting(const PhongLighting& lighting);
  uint32_t add_phong_triangle(const PhongTriangle& triangle);
  // A textured triangle's coordinate planes, beside it as Phong planes are.
  uint32_t add_textured_triangle(const TexturedTriangle& triangle);
  // An antialiased point's or line's region.
  uint32_t add_smooth_shape(const SmoothShape& shape);
  // A pixel rectangle's image, kept alive until the scene is rasterized.
  uint32_t add_image(std::shared_ptr<const PixelImage> image);
  void clear();

  bool empty() const { return triangles_.empty(); }
  size_t triangle_count() const { return triangles_.size(); }
  int tiles_x() const { return tiles_x_; }
  int tiles_y() const { return tiles_y_; }
  const std::vector<uint32_t>& bin(int tile_index) const {
    return bins_[static_cast<size_t>(tile_index)];
  }
  const std::vector<int>& occupied_tiles() const { return occupied_; }
  const SetupTriangle& triangle(uint32_t index) const { return triangles_[index]; }
  const FragmentState& state(uint32_t index) const { return states_[index]; }
  const PhongTriangle& phong_triangle(uint32_t index) const { return phong_triangles_[index]; }
  const PhongLighting& phong_lighting(uint32_t index) const { return phong_lightings_[index]; }
  const PixelImage& image(uint32_t index) const { return *images_[index]; }
  const TexturedTriangle& textured_triangle(uint32_t index) const {
    return textured_triangles_[index];
  }
  const SmoothShape& smooth_shape(uint32_t index) const { return smooth_shapes_[index]; }

 private:
  int tiles_x_ = 0, tiles_y_ = 0;
  bool multisample_ = false;
  std::vector<std::vector<uint32_t>> bins_;
  std::vector<int> occupied_;  // tiles with a non-empty bin, in first-use order
  std::vector<SetupTriangle> triangles_;
  std::vector<FragmentState> states_;
  std::vector<PhongTriangle> phong_triangles_;
  std::vector<PhongLighting> phong_lightings_;
  std::vector<TexturedTriangle> textured_triangles_;
  std::vector<SmoothShape> smooth_shapes_;
  std::vector<std::shared_ptr<const PixelImage>> images_;
};

}  // namespace candela::pipeline
