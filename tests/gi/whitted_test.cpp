#include "gi/raytrace/whitted.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/transform.hpp"
#include "gi/raytrace/optics.hpp"
#include "gi/raytrace/path_tracer.hpp"
#include "test_worlds.hpp"

namespace candela::gi {
namespace {

using testing::add_area_light;
using testing::add_material;
using testing::add_quad;
using testing::add_sphere;
using testing::emitter;
using testing::lambert;

SurfaceMaterial black() {
  return emitter({0, 0, 0});
}

Vec3 trace(const World& world, const Ray& ray, const WhittedOptions& options = {}) {
  const RayScene scene(world);
  Random random(1, 2);
  TraceCounters counters;
  return trace_whitted(scene, ray, 0, options, random, counters);
}

// A mirror in the plane z = 0; the eye ray from (0, 0, 5) to (1, 0, 0)
// reflects along (1, 0, 5) and meets the plane x = 3 at (3, 0, 10): a small
// green emitter there is seen in the mirror, one moved by 0.3 is not.
TEST(Whitted, MirrorShowsWhatLiesAlongTheReflectedRay) {
  for (const float shift : {0.0f, 0.3f}) {
    World world;
    world.ambient = {0, 0, 0};
    SurfaceMaterial mirror = black();
    mirror.reflectance = {1, 1, 1};
    add_quad(world, {-5, -5, 0}, {10, 0, 0}, {0, 10, 0}, add_material(world, mirror));
    const uint32_t green = add_material(world, emitter({0, 1, 0}));
    // Facing −x: u × v = (0, 0, 1) × (0, 1, 0) = (−1, 0, 0).
    add_quad(world, {3, -0.1f, 9.9f + shift}, {0, 0, 0.2f}, {0, 0.2f, 0}, green);
    const Vec3 c = trace(world, {{0, 0, 5}, normalize(Vec3{1, 0, -5})});
    if (shift == 0.0f) {
      EXPECT_NEAR(c.y, 1.0f, 1e-6f);
    } else {
      EXPECT_EQ(c.y, 0.0f);
    }
    EXPECT_EQ(c.x, 0.0f);
  }
}

// Inside glass (n = 1.5) under a flat interface z = 0: red sky above, blue
// floor below. Below the critical angle asin(1/1.5) = 41.81° light leaves
// (red, with the Fresnel share of blue); above it, total internal reflection
// shows only blue.
TEST(Whitted, RefractionFresnelAndTotalInternalReflection) {
  World world;
  world.ambient = {0, 0, 0};
  SurfaceMaterial glass = black();
  glass.transmittance = {1, 1, 1};
  glass.ior = 1.5f;
  add_quad(world, {-50, -50, 0}, {100, 0, 0}, {0, 100, 0}, add_material(world, glass));
  add_quad(world, {-500, -500, 5}, {0, 1000, 0}, {1000, 0, 0},
           add_material(world, emitter({1, 0, 0})));
  add_quad(world, {-500, -500, -5}, {1000, 0, 0}, {0, 1000, 0},
           add_material(world, emitter({0, 0, 1})));
  const auto at_angle = [&](float degrees) {
    const float a = radians(degrees);
    return trace(world, {{0, 0, -1}, {std::sin(a), 0, std::cos(a)}});
  };
  const Vec3 normal = at_angle(0.0f);
  EXPECT_NEAR(normal.z, 0.04f, 1e-4f);  // ((1.5 − 1) / (1.5 + 1))²
  EXPECT_NEAR(normal.x, 0.96f, 1e-4f);
  const Vec3 below = at_angle(41.0f);
  EXPECT_GT(below.x, 0.3f);
  EXPECT_NEAR(below.x + below.z, 1.0f, 1e-4f);
  EXPECT_NEAR(below.z, fresnel_dielectric(std::cos(radians(41.0f)), 1.5f, 1.0f), 1e-3f);
  const Vec3 beyond = at_angle(42.5f);
  EXPECT_EQ(beyond.x, 0.0f);
  EXPECT_NEAR(beyond.z, 1.0f, 1e-6f);
}

// A glass sphere refracts a centred ray straight through; a ray off the
// centre is bent towards the axis (Snell's law at both surfaces).
TEST(Whitted, GlassSphereBendsRaysAsSnellSays) {
  World world;
  world.ambient = {0, 0, 0};
  SurfaceMaterial glass = black();
  glass.transmittance = {1, 1, 1};
  glass.ior = 1.5f;
  add_sphere(world, {0, 0, 0}, 1.0f, add_material(world, glass));
  // The ray y = 0.5 entering at 30° leaves with a deviation of
  // 2·(30° − asin(sin 30° / 1.5)) = 21.06°: it meets the plane z = −10 at
  // a known y. A small emitter there is seen through the sphere.
  const float incidence = std::asin(0.5f), refracted = std::asin(0.5f / 1.5f);
  const float deviation = 2.0f * (incidence - refracted);
  // Exit point: the chord through the sphere at the refracted angle.
  const Vec3 entry{0, 0.5f, std::sqrt(0.75f)};
  const Vec3 inside =
      normalize(Vec3{0, -std::sin(incidence - refracted), -std::cos(incidence - refracted)});
  const float chord = -2.0f * dot(entry, inside);
  const Vec3 exit = entry + inside * chord;
  const Vec3 out{0, -std::sin(deviation), -std::cos(deviation)};
  const float t = (-10.0f - exit.z) / out.z;
  const float y = exit.y + out.y * t;
  add_quad(world, {-0.05f, y - 0.05f, -10}, {0.1f, 0, 0}, {0, 0.1f, 0},
           add_material(world, emitter({0, 1, 0})));
  const Vec3 c = trace(world, {{0, 0.5f, 5}, {0, 0, -1}});
  // Two surfaces transmit (1 − F)² ≈ 0.9 of it.
  EXPECT_GT(c.y, 0.85f);
  const Vec3 missed = trace(world, {{0, 0.56f, 5}, {0, 0, -1}});
  EXPECT_LT(missed.y, 0.1f);
}

// Hard shadow: a floor point behind an occluder from a point light gets
// only ambient; unoccluded it gets the diffuse term too.
TEST(Whitted, HardAndSoftShadows) {
  World world;
  world.ambient = {0, 0, 0};
  const uint32_t white = add_material(world, lambert({1, 1, 1}));
  add_quad(world, {-10, -1, -20}, {0, 0, 20}, {20, 0, 0}, white);      // floor y = −1, facing up
  add_quad(world, {-0.5f, 0.5f, -5.5f}, {1, 0, 0}, {0, 0, 1}, white);  // occluder, facing down
  WorldLight point;
  point.gl.position = {0, 3, -5, 1};
  point.gl.diffuse = {1, 1, 1, 1};
  point.gl.enabled = true;
  world.lights.push_back(point);
  const Ray shadowed{{0, 0, 0}, normalize(Vec3{0, -1, -5})};
  const Ray lit{{0, 0, 0}, normalize(Vec3{-3, -1, -5})};
  EXPECT_NEAR(trace(world, shadowed).x, 0.0f, 1e-6f);
  EXPECT_GT(trace(world, lit).x, 0.2f);
  WhittedOptions no_shadows;
  no_shadows.shadows = false;
  EXPECT_GT(trace(world, shadowed, no_shadows).x, 0.5f);
  // An area light half hidden: the penumbra is between 0 and 1 of it.
  World soft = world;
  soft.lights.clear();
  add_area_light(soft, {-2, 3, -5}, {0, 0, 0.01f}, {2, 0, 0}, {1, 1, 1});
  soft.lights[0].gl.position = {-1, 3, -5, 1};
  const Ray penumbra{{0, 0, 0}, normalize(Vec3{-0.45f, -1, -5})};
  WhittedOptions options;
  options.area_light_samples = 8;
  const float full = trace(soft, penumbra, no_shadows).x;
  const float partial = trace(soft, penumbra, options).x;
  EXPECT_GT(partial, 0.1f * full);
  EXPECT_LT(partial, 0.9f * full);
}

World cornell_with_glass(Vec2i size) {
  World world = testing::small_cornell_box(size);
  SurfaceMaterial glass = black();
  glass.transmittance = {0.9f, 0.9f, 0.9f};
  glass.reflectance = {0.1f, 0.1f, 0.1f};
  glass.ior = 1.5f;
  add_sphere(world, {-0.4f, -0.5f, -3.8f}, 0.35f, add_material(world, glass));
  return world;
}

TEST(Whitted, ImageIsTheSameForAnyThreadCount) {
  const World world = cornell_with_glass({24, 24});
  const RayScene scene(world);
  WhittedOptions options;
  options.samples = 2;
  options.thread_count = 1;
  const RenderResult one = render_whitted(scene, options);
  options.thread_count = 2;
  const RenderResult two = render_whitted(scene, options);
  ASSERT_EQ(one.image.size(), two.image.size());
  for (size_t i = 0; i < one.image.size(); ++i) ASSERT_EQ(one.image.data()[i], two.image.data()[i]);
  EXPECT_GT(one.rays, 24 * 24 * 2);
}

// Degenerate triangles, NaN normals, a light inside an object, NaN and
// infinite light positions, a zero-area area light: finite colours only.
TEST(Whitted, BadScenesNeverGiveNanPixels) {
  World world = cornell_with_glass({16, 16});
  const float nan = std::nanf("");
  TriangleGeometry bad;
  bad.positions = {{0, 0, -4}, {0, 0, -4}, {0.1f, 0, -4}, {nan, 0, -4}, {0, 1e30f, -4}, {1, 1, -4}};
  bad.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 2, 5}};
  world.geometry.meshes.push_back(bad);
  world.mesh_normals.push_back(
      {{nan, 0, 0}, {0, 0, 0}, {kInfinity, 0, 0}, {0, 0, 1}, {0, 0, 1}, {nan, nan, nan}});
  world.geometry.instances.push_back({GeometryKind::kTriangles,
                                      static_cast<uint32_t>(world.geometry.meshes.size() - 1),
                                      Mat4::identity()});
  world.objects.push_back({0, -1});
  WorldLight inside;  // inside the block sphere
  inside.gl.position = {0.35f, -0.6f, -4.2f, 1};
  inside.gl.diffuse = {1, 1, 1, 1};
  inside.gl.enabled = true;
  world.lights.push_back(inside);
  WorldLight broken = inside;
  broken.gl.position = {nan, 0, 0, 1};
  world.lights.push_back(broken);
  broken.gl.position = {kInfinity, 0, 0, 0};
  world.lights.push_back(broken);
  add_area_light(world, {0, 0.5f, -4}, {0, 0, 0}, {0, 0, 0}, {1, 1, 1});
  const RayScene scene(world);
  WhittedOptions whitted;
  const RenderResult image = render_whitted(scene, whitted);
  EXPECT_EQ(image.non_finite_pixels, 0);
  PathOptions path;
  path.samples = 4;
  const RenderResult traced = render_path(scene, path);
  EXPECT_EQ(traced.non_finite_pixels, 0);
  // Single paths too (render_path drops a non-finite path silently).
  Random random(3, 4);
  TraceCounters counters;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const Ray ray{{0, 0, 0}, normalize(Vec3{(x - 8) / 16.0f, (y - 8) / 16.0f, -1})};
      const Vec3 c = trace_path(scene, ray, path, random, counters);
      ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) << x << "," << y;
    }
}

}  // namespace
}  // namespace candela::gi
