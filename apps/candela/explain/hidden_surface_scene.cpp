#include "explain/hidden_surface_scene.hpp"

#include <algorithm>
#include <cmath>

#include "explain/canvas.hpp"

namespace candela::explain {
namespace {

// A bar of half-width 6 from a to b (extended 12 past each end), its depth
// rising linearly from z_a at a to z_b at b, so the quad is planar.
raster::DepthPolygon bar(Vec2 a, Vec2 b, float z_a, float z_b, Rgba8 color) {
  float dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
  Vec2 u{dx / length, dy / length}, n{-u.y * 6, u.x * 6};
  constexpr float kOverhang = 12;
  Vec2 start{a.x - u.x * kOverhang, a.y - u.y * kOverhang};
  Vec2 end{b.x + u.x * kOverhang, b.y + u.y * kOverhang};
  float slope = (z_b - z_a) / length;
  float z_start = z_a - slope * kOverhang, z_end = z_b + slope * kOverhang;
  return {{{start.x + n.x, start.y + n.y, z_start},
           {start.x - n.x, start.y - n.y, z_start},
           {end.x - n.x, end.y - n.y, z_end},
           {end.x + n.x, end.y + n.y, z_end}},
          color};
}

}  // namespace

std::vector<raster::DepthPolygon> hidden_surface_scene() {
  // Corners of the pinwheel: each bar starts near at one corner and ends far
  // at the next, where the next bar starts near: a cycle no order can draw.
  Vec2 p{18, 82}, q{92, 82}, r{55, 16};
  return {bar(p, q, 0.25f, 0.75f, colors::kRed),
          bar(q, r, 0.25f, 0.75f, colors::kGreen),
          bar(r, p, 0.25f, 0.75f, colors::kBlue),
          // Two triangles that pierce each other along x = 132.
          {{{108, 20, 0.2f}, {156, 30, 0.8f}, {132, 88, 0.5f}}, colors::kOrange},
          {{{108, 40, 0.8f}, {156, 22, 0.2f}, {140, 80, 0.5f}}, colors::kPurple}};
}

HiddenSurfaceImages render_hidden_surface_scene(Rgba8 background) {
  std::vector<raster::DepthPolygon> scene = hidden_surface_scene();
  HiddenSurfaceImages out;
  out.sort = raster::trace_depth_sort_newell(scene, {0, 0, kSceneWidth, kSceneHeight});
  out.painter = ImageRgba8(kSceneWidth, kSceneHeight, background);
  raster::draw_polygons_in_order(out.painter, scene, out.sort.order);
  out.zbuffer = ImageRgba8(kSceneWidth, kSceneHeight, background);
  out.depth = DepthBuffer(kSceneWidth, kSceneHeight, 1.0f);
  raster::draw_polygons_depth_buffered(out.zbuffer, out.depth, scene);
  return out;
}

ImageRgba8 depth_as_grey(const DepthBuffer& depth) {
  ImageRgba8 grey(depth.width(), depth.height());
  for (int y = 0; y < depth.height(); ++y)
    for (int x = 0; x < depth.width(); ++x) {
      float z = depth.at(x, y);
      auto level =
          static_cast<uint8_t>(z >= 1.0f ? 255 : std::lround(30 + 190 * std::clamp(z, 0.0f, 1.0f)));
      grey.at(x, depth.height() - 1 - y) = {level, level, level, 255};
    }
  return grey;
}

}  // namespace candela::explain
