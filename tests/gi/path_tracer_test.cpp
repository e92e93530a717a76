#include "gi/raytrace/path_tracer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/transform.hpp"
#include "test_worlds.hpp"

namespace candela::gi {
namespace {

using testing::add_area_light;
using testing::add_material;
using testing::add_quad;
using testing::add_sphere;
using testing::lambert;

// The mean radiance along `count` copies of one ray.
Vec3 mean_radiance(const RayScene& scene, const Ray& ray, int count, const PathOptions& options) {
  Random random(options.seed, 77);
  TraceCounters counters;
  Vec3 sum{};
  for (int i = 0; i < count; ++i) sum += trace_path(scene, ray, options, random, counters);
  return sum / static_cast<float>(count);
}

// White furnace: inside a uniform environment of radiance 1 a closed convex
// object of albedo ρ reflects exactly ρ (Lambert), and a lossless glass
// sphere returns exactly 1 — whatever path it takes.
TEST(PathTracer, WhiteFurnace) {
  for (const bool glass : {false, true}) {
    World world;
    world.background = {1, 1, 1};
    SurfaceMaterial material = lambert({0.8f, 0.8f, 0.8f});
    if (glass) {
      material = lambert({0, 0, 0});
      material.transmittance = {1, 1, 1};
      material.ior = 1.5f;
    }
    add_sphere(world, {0, 0, -4}, 1.0f, add_material(world, material));
    const RayScene scene(world);
    PathOptions options;
    const float expected = glass ? 1.0f : 0.8f;
    for (const float y : {0.0f, 0.5f, 0.9f}) {
      const Vec3 c = mean_radiance(scene, {{0, y, 0}, {0, 0, -1}}, 2000, options);
      EXPECT_NEAR(c.x, expected, 0.01f * expected) << "glass " << glass << " y " << y;
      EXPECT_NEAR(c.y, expected, 0.01f * expected);
    }
  }
}

// Irradiance at the centre below a square light of side 2a at height h
// (radiance L, parallel): E = 4·L·[X/√(1+X²)·atan(X/√(1+X²))] per corner
// rectangle, X = a/h (the form factor of a point to a parallel rectangle
// with a corner above it, Howell's catalogue C-11, summed over 4). A Lambert
// floor of albedo ρ reflects L_o = ρ/π · E.
TEST(PathTracer, IrradianceBelowASquareLight) {
  const float a = 0.5f, h = 1.0f, radiance = 3.0f, albedo = 0.6f;
  World world;
  const uint32_t floor = add_material(world, lambert({albedo, albedo, albedo}));
  add_quad(world, {-20, 0, 20}, {40, 0, 0}, {0, 0, -40}, floor);  // y = 0, facing up
  add_area_light(world, {-a, h, -a}, {2 * a, 0, 0}, {0, 0, 2 * a}, {radiance, radiance, radiance});
  const RayScene scene(world);
  const double x = a / h, s = std::sqrt(1.0 + x * x);
  const double corner = x / s * std::atan(x / s) + x / s * std::atan(x / s);
  const double irradiance = radiance * 4.0 * corner / 2.0;
  const double expected = albedo / 3.14159265358979 * irradiance;
  PathOptions options;
  options.max_depth = 2;
  const Vec3 c = mean_radiance(scene, {{0, 0.5f, 0}, {0, -1, 0}}, 4000, options);
  EXPECT_NEAR(c.x, expected, 0.01 * expected);
}

// The error falls as 1/√samples: 16× the samples, ¼ the RMS error, against
// the project's own high-sample render of a small Cornell box.
TEST(PathTracer, ErrorFallsAsOneOverRootSamples) {
  const World world = testing::small_cornell_box({12, 12});
  const RayScene scene(world);
  PathOptions options;
  options.seed = 11;
  options.samples = 1024;
  const ImageRgbaF reference = render_path(scene, options).image;
  const auto rms_error = [&](int samples) {
    options.samples = samples;
    options.seed = static_cast<uint32_t>(samples);
    const ImageRgbaF image = render_path(scene, options).image;
    double sum = 0.0;
    for (size_t i = 0; i < image.size(); ++i) {
      const Vec4 d = image.data()[i] - reference.data()[i];
      sum += d.x * d.x + d.y * d.y + d.z * d.z;
    }
    return std::sqrt(sum / static_cast<double>(image.size()));
  };
  const double e4 = rms_error(4), e64 = rms_error(64);
  EXPECT_GT(e4 / e64, 3.0);
  EXPECT_LT(e4 / e64, 5.0);
}

TEST(PathTracer, ImageIsTheSameForAnyThreadCount) {
  const World world = testing::small_cornell_box({20, 20});
  const RayScene scene(world);
  PathOptions options;
  options.samples = 3;
  options.thread_count = 1;
  const RenderResult one = render_path(scene, options);
  options.thread_count = 2;
  const RenderResult two = render_path(scene, options);
  for (size_t i = 0; i < one.image.size(); ++i) ASSERT_EQ(one.image.data()[i], two.image.data()[i]);
  options.seed = 1;
  const RenderResult other_seed = render_path(scene, options);
  size_t different = 0;
  for (size_t i = 0; i < one.image.size(); ++i)
    different += !(one.image.data()[i] == other_seed.image.data()[i]);
  EXPECT_GT(different, one.image.size() / 2);
}

// The normalised Phong lobe conserves energy: under a uniform environment a
// glossy-only surface reflects at most ks (less at grazing, where part of
// the lobe falls below the horizon).
TEST(PathTracer, GlossyLobeNeverCreatesEnergy) {
  World world;
  world.background = {1, 1, 1};
  SurfaceMaterial glossy = lambert({0, 0, 0});
  glossy.phong.specular = {0.9f, 0.9f, 0.9f, 1};
  glossy.phong.shininess = 20.0f;
  add_quad(world, {-50, -1, 50}, {100, 0, 0}, {0, 0, -100}, add_material(world, glossy));
  const RayScene scene(world);
  PathOptions options;
  options.max_depth = 2;
  const Vec3 straight = mean_radiance(scene, {{0, 0, 0}, {0, -1, 0}}, 4000, options);
  EXPECT_NEAR(straight.x, 0.9f, 0.03f);
  const Vec3 grazing =
      mean_radiance(scene, {{0, 0, 0}, normalize(Vec3{0, -0.2f, -1})}, 4000, options);
  EXPECT_LT(grazing.x, 0.9f);
  EXPECT_GT(grazing.x, 0.1f);
}

}  // namespace
}  // namespace candela::gi
