// The ray-tracing renderers of scenes (render/raytrace_renderer.hpp): the
// Whitted tracer's local term is the rasterizer's per-fragment Phong
// lighting, so a scene where nothing casts a visible shadow and nothing
// reflects or refracts renders the same through both, within the
// differential thresholds of tests/conformance ("filled": ≥ 99.5 % of the
// pixels within 2/255 and PSNR ≥ 40 dB) — the rays through pixel centres
// meet the tessellated surfaces the rasterizer fills, and the same lighting
// function lights them.
#include "render/raytrace_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/transform.hpp"
#include "image_output.hpp"
#include "render/raster_renderer.hpp"
#include "scene/scene_reader.hpp"

namespace candela::render {
namespace {

scene::Material phong_material(Vec3 diffuse, Vec3 specular, float shininess) {
  scene::Material m = scene::default_material();
  m.phong.ambient = {diffuse * 0.3f, 1.0f};
  m.phong.diffuse = {diffuse, 1.0f};
  m.phong.specular = {specular, 1.0f};
  m.phong.shininess = shininess;
  return m;
}

// Lights at the eye: every point the camera sees is lit, none shadowed.
scene::Scene unshadowed_scene() {
  scene::Scene s;
  s.camera.eye = {1.5f, 2.0f, 5.0f};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y = 40.0f;
  s.ambient = {0.1f, 0.1f, 0.1f};
  s.background = {0.1f, 0.1f, 0.2f};
  scene::Light point;
  point.position = s.camera.eye;
  point.diffuse = {0.8f, 0.8f, 0.7f};
  point.specular = {0.6f, 0.6f, 0.6f};
  point.attenuation = {1.0f, 0.02f, 0.0f};
  s.lights.push_back(point);
  scene::Light spot = point;
  spot.type = scene::LightType::kSpot;
  spot.spot_direction = normalize(s.camera.target - s.camera.eye);
  spot.spot_cutoff = 12.0f;
  spot.spot_exponent = 4.0f;
  spot.diffuse = {0.3f, 0.2f, 0.0f};
  s.lights.push_back(spot);
  s.materials = {phong_material({0.7f, 0.2f, 0.2f}, {0.5f, 0.5f, 0.5f}, 30.0f),
                 phong_material({0.2f, 0.6f, 0.3f}, {0.3f, 0.3f, 0.3f}, 10.0f),
                 phong_material({0.6f, 0.6f, 0.6f}, {0.0f, 0.0f, 0.0f}, 0.0f)};
  s.objects.push_back({"box", scene::Box{{-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}, 2},
                       translate({-0.6f, 0, 0}) * rotate(30, {0, 1, 0}), 0});
  s.objects.push_back({"cylinder", scene::Cylinder{{0, 0, 0}, {0, 1.2f, 0}, 0.4f, true, 32},
                       translate({0.9f, 0, 0.3f}), 1});
  s.objects.push_back(
      {"floor", scene::Quad{{-3, 0, 3}, {6, 0, 0}, {0, 0, -6}, 8}, Mat4::identity(), 2});
  return s;
}

// The share of pixels within 2/255 on R, G and B, and the PSNR.
void compare(const ImageRgba8& ray, const ImageRgba8& raster, double& fraction, double& psnr) {
  size_t within = 0;
  double squared = 0.0;
  for (size_t i = 0; i < ray.size(); ++i) {
    const Rgba8 a = ray.data()[i], b = raster.data()[i];
    const int d[3] = {a.r - b.r, a.g - b.g, a.b - b.b};
    within += std::abs(d[0]) <= 2 && std::abs(d[1]) <= 2 && std::abs(d[2]) <= 2;
    squared += d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  fraction = static_cast<double>(within) / static_cast<double>(ray.size());
  const double mse = squared / (3.0 * static_cast<double>(ray.size()));
  psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

TEST(RaytraceRenderer, WhittedLocalTermMatchesRasterPhong) {
  const scene::Scene s = unshadowed_scene();
  const Vec2i size{96, 96};
  const ImageRgba8 raster = cli::encode_8bit(render_raster(s, {Shading::kPhong, size, 2}).image);
  RayTraceOptions options;
  options.size = size;
  options.thread_count = 2;
  const RayTraceResult traced = render_ray_traced(s, options);
  const ImageRgba8 ray = cli::encode_8bit(traced.image);
  ASSERT_EQ(ray.size(), raster.size());
  double fraction = 0.0, psnr = 0.0;
  compare(ray, raster, fraction, psnr);
  std::printf("raster vs Whitted: %.4f of pixels within 2/255, PSNR %.1f dB\n", fraction, psnr);
  EXPECT_GE(fraction, 0.995) << "PSNR " << psnr;
  EXPECT_GE(psnr, 40.0);
  // Shadows are what changes when a light moves off the eye.
  scene::Scene shadowed = s;
  shadowed.lights[0].position = {-3, 4, 1};
  const ImageRgba8 with_shadows = cli::encode_8bit(render_ray_traced(shadowed, options).image);
  const ImageRgba8 raster_moved =
      cli::encode_8bit(render_raster(shadowed, {Shading::kPhong, size, 2}).image);
  size_t darker = 0;
  for (size_t i = 0; i < ray.size(); ++i)
    darker += with_shadows.data()[i].r + 8 < raster_moved.data()[i].r;
  EXPECT_GT(darker, ray.size() / 50);
}

// Orthographic: the local viewer is still the eye at the origin (not the
// ray's origin). Lit by a directional light along the view, which nothing
// visible can shadow.
TEST(RaytraceRenderer, OrthographicWhittedMatchesRasterPhong) {
  scene::Scene s = unshadowed_scene();
  s.camera.projection = scene::Projection::kOrthographic;
  s.camera.left = s.camera.bottom = -2.5f;
  s.camera.right = s.camera.top = 2.5f;
  s.lights.resize(1);
  s.lights[0].type = scene::LightType::kDirectional;
  s.lights[0].direction = s.camera.target - s.camera.eye;
  const Vec2i size{80, 80};
  const ImageRgba8 raster = cli::encode_8bit(render_raster(s, {Shading::kPhong, size, 2}).image);
  RayTraceOptions options;
  options.size = size;
  const ImageRgba8 ray = cli::encode_8bit(render_ray_traced(s, options).image);
  double fraction = 0.0, psnr = 0.0;
  compare(ray, raster, fraction, psnr);
  std::printf("raster vs Whitted, orthographic: %.4f within 2/255, PSNR %.1f dB\n", fraction, psnr);
  // The scene fills much of the view.
  const Rgba8 background = ray.data()[0];
  size_t scene_pixels = 0;
  for (size_t i = 0; i < ray.size(); ++i) scene_pixels += !(ray.data()[i] == background);
  EXPECT_GT(scene_pixels, ray.size() / 4);
  EXPECT_GE(fraction, 0.995) << "PSNR " << psnr;
  EXPECT_GE(psnr, 40.0);
}

TEST(RaytraceRenderer, ExampleScenesRenderWithoutNonFinitePixels) {
  for (const char* name : {"spheres.json", "mirror-glass.json", "cornell-box.json"}) {
    Result<scene::LoadedScene> loaded =
        scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/" + name, {true});
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    for (const RayTracer tracer : {RayTracer::kWhitted, RayTracer::kPath}) {
      RayTraceOptions options;
      options.tracer = tracer;
      options.size = {24, 24};
      options.samples = 2;
      const RayTraceResult result = render_ray_traced(loaded->scene, options);
      EXPECT_TRUE(result.warnings.empty()) << name;
      EXPECT_GT(result.rays, 24 * 24);
      double sum = 0.0;
      for (size_t i = 0; i < result.image.size(); ++i) sum += result.image.data()[i].x;
      EXPECT_GT(sum, 0.0) << name;
    }
  }
}

}  // namespace
}  // namespace candela::render
