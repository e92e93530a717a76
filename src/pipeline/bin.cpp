#include "pipeline/bin.hpp"

namespace candela::pipeline {

void Scene::reset(int width, int height, bool multisample) {
  clear();
  multisample_ = multisample;
  tiles_x_ = (std::max(width, 0) + raster::kTileSize - 1) / raster::kTileSize;
  tiles_y_ = (std::max(height, 0) + raster::kTileSize - 1) / raster::kTileSize;
  bins_.resize(static_cast<size_t>(tiles_x_) * static_cast<size_t>(tiles_y_));
}

uint32_t Scene::add_state(const FragmentState& state) {
  states_.push_back(state);
  return static_cast<uint32_t>(states_.size() - 1);
}

uint32_t Scene::add_phong_lighting(const PhongLighting& lighting) {
  phong_lightings_.push_back(lighting);
  return static_cast<uint32_t>(phong_lightings_.size() - 1);
}

uint32_t Scene::add_phong_triangle(const PhongTriangle& triangle) {
  phong_triangles_.push_back(triangle);
  return static_cast<uint32_t>(phong_triangles_.size() - 1);
}

uint32_t Scene::add_smooth_shape(const SmoothShape& shape) {
  smooth_shapes_.push_back(shape);
  return static_cast<uint32_t>(smooth_shapes_.size() - 1);
}

uint32_t Scene::add_textured_triangle(const TexturedTriangle& triangle) {
  textured_triangles_.push_back(triangle);
  return static_cast<uint32_t>(textured_triangles_.size() - 1);
}

uint32_t Scene::add_image(std::shared_ptr<const PixelImage> image) {
  images_.push_back(std::move(image));
  return static_cast<uint32_t>(images_.size() - 1);
}

void Scene::add_triangle(const SetupTriangle& triangle) {
  const auto index = static_cast<uint32_t>(triangles_.size());
  triangles_.push_back(triangle);
  const raster::TileRange range = raster::tiles_overlapped(triangle.edges);
  const int x0 = std::max(range.x0, 0), y0 = std::max(range.y0, 0);
  const int x1 = std::min(range.x1, tiles_x_), y1 = std::min(range.y1, tiles_y_);
  // A box of one tile needs no corner test (the box is not empty); a
  // multisampled triangle none at pixel centres.
  const bool corner_test = !multisample_ && (x1 - x0) * (y1 - y0) > 1;
  for (int ty = y0; ty < y1; ++ty) {
    for (int tx = x0; tx < x1; ++tx) {
      if (corner_test &&
          raster::test_tile(triangle.edges, {tx, ty}) == raster::RegionTest::kOutside)
        continue;
      std::vector<uint32_t>& bin = bins_[static_cast<size_t>(ty * tiles_x_ + tx)];
      if (bin.empty()) occupied_.push_back(ty * tiles_x_ + tx);
      bin.push_back(index);
    }
  }
}

void Scene::clear() {
  for (int tile : occupied_) bins_[static_cast<size_t>(tile)].clear();
  occupied_.clear();
  triangles_.clear();
  states_.clear();
  phong_triangles_.clear();
  textured_triangles_.clear();
  smooth_shapes_.clear();
  phong_lightings_.clear();
  images_.clear();
}

}  // namespace candela::pipeline
