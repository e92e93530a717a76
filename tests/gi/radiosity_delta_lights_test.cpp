// Point, spot and directional lights in the radiosity solution: their first
// reflection against OpenGL's diffuse term, shadows, cones, and the energy
// they put into a closed room.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gi/radiosity/delta_lights.hpp"
#include "gi/radiosity/solver.hpp"
#include "gi/radiosity_worlds.hpp"

namespace candela::gi::radiosity {
namespace {

const std::vector<SurfaceMaterial> kGrey{{{0, 0, 0}, {0.5f, 0.5f, 0.5f}}};

shade::Light point_light(Vec3 position, Vec3 colour) {
  shade::Light light;
  light.position = {position, 1.0f};
  light.diffuse = {colour, 1.0f};
  light.quadratic_attenuation = 1.0f, light.constant_attenuation = 0.0f;
  light.enabled = true;
  return light;
}

// The 2 × 2 floor at y = 0 facing up, alone: no light comes back, so every
// element shows the light's first reflection and nothing else.
RadiosityMesh floor_mesh(std::vector<InputTriangle>& triangles) {
  testing::add_quad(triangles, {-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, 0);
  MeshOptions options;
  options.patch_size = 0.5f, options.element_size = 0.25f;
  return build_mesh(triangles, kGrey, options);
}

TEST(RadiosityDeltaLights, APointLightGivesTheDiffuseTermOnAnOpenFloor) {
  std::vector<InputTriangle> triangles;
  RadiosityMesh mesh = floor_mesh(triangles);
  SolverOptions options;
  const Vec3 light{0.2f, 1.5f, -0.1f};
  options.delta_lights = {point_light(light, {1.0f, 0.5f, 0.25f})};
  const SolveStats stats = solve(mesh, nullptr, options);
  EXPECT_TRUE(stats.converged);
  int lit = 0;
  for (uint32_t e : leaf_elements(mesh)) {
    const Element& element = mesh.elements[e];
    const Vec3 to_light = light - element.centre;
    const float d2 = dot(to_light, to_light);
    const float expected = 0.5f * (to_light.y / std::sqrt(d2)) / d2;  // ρ cos θ / d²
    EXPECT_NEAR(element.radiosity.x, expected, 1e-4f * expected) << e;
    EXPECT_NEAR(element.radiosity.y, 0.5f * expected, 1e-4f * expected) << e;
    EXPECT_NEAR(element.radiosity.z, 0.25f * expected, 1e-4f * expected) << e;
    EXPECT_EQ(element.direct, element.radiosity);
    lit += expected > 0.0f;
  }
  EXPECT_GT(lit, 100);
}

TEST(RadiosityDeltaLights, ShadowsConesAndDirections) {
  // A plate over the floor's −x half hides a point light straight above.
  std::vector<InputTriangle> scene;
  testing::add_quad(scene, {-1.0f, 1.0f, -1.0f}, {1.0f, 0, 0}, {0, 0, 2.0f}, 0);  // faces −y
  const Accel accel = testing::accel_of(scene);
  const shade::Light above = point_light({0.0f, 2.0f, 0.0f}, {1, 1, 1});
  EXPECT_EQ(delta_light_radiance(above, &accel, {-0.5f, 0, 0}, {0, 1, 0}, 1e-4f), Vec3{});
  EXPECT_GT(delta_light_radiance(above, &accel, {0.5f, 0, 0}, {0, 1, 0}, 1e-4f).x, 0.0f);
  EXPECT_GT(delta_light_radiance(above, nullptr, {-0.5f, 0, 0}, {0, 1, 0}, 1e-4f).x, 0.0f);
  // Behind the surface: nothing.
  EXPECT_EQ(delta_light_radiance(above, nullptr, {0.5f, 0, 0}, {0, -1, 0}, 1e-4f), Vec3{});

  // A spot light pointing down with a 30° cone lights inside it only.
  shade::Light spot = point_light({0.0f, 1.0f, 0.0f}, {1, 1, 1});
  spot.spot_direction = {0, -1, 0}, spot.spot_cutoff = 30.0f, spot.spot_exponent = 2.0f;
  const Vec3 inside{0.3f, 0, 0}, outside{0.8f, 0, 0};  // 16.7° and 38.7° off the axis
  const float cos_inside = 1.0f / std::sqrt(1.09f);
  EXPECT_NEAR(delta_light_radiance(spot, nullptr, inside, {0, 1, 0}, 1e-4f).x,
              cos_inside * cos_inside * cos_inside / 1.09f, 1e-5f);  // spot², cos θ, 1/d²
  EXPECT_EQ(delta_light_radiance(spot, nullptr, outside, {0, 1, 0}, 1e-4f), Vec3{});

  // A directional light (w = 0) from 60° off the normal, no attenuation.
  shade::Light sun;
  sun.enabled = true, sun.diffuse = {2, 2, 2, 1};
  sun.position = {std::sin(1.0471976f), std::cos(1.0471976f), 0.0f, 0.0f};
  EXPECT_NEAR(delta_light_radiance(sun, nullptr, {5, 0, 5}, {0, 1, 0}, 1e-4f).x, 1.0f, 1e-5f);

  // Bad input gives nothing, never NaN.
  shade::Light broken = above;
  broken.position = {std::nanf(""), 0, 0, 1};
  EXPECT_EQ(delta_light_radiance(broken, &accel, {0, 0, 0}, {0, 1, 0}, 1e-4f), Vec3{});
  EXPECT_EQ(delta_light_radiance(above, &accel, {0, 0, 0}, {std::nanf(""), 1, 0}, 1e-4f), Vec3{});
  shade::Light off = above;
  off.enabled = false;
  EXPECT_EQ(delta_light_radiance(off, &accel, {0.5f, 0, 0}, {0, 1, 0}, 1e-4f), Vec3{});
}

TEST(RadiosityDeltaLights, APointLightInAClosedRoomReflectsTheSeriesAndGaussSeidelAgrees) {
  // A point light in the middle of a closed grey room: the first reflection
  // is shot like an emitter's light. Hemicube factors from the shooters
  // alone (no near-field ray casting) sum to one over a closed room, so
  // at any stop the solution's power is the first reflection + ρ × the
  // power shot, and converged the first reflection × 1/(1 − ρ), which
  // Gauss–Seidel reaches too.
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 0);
  const Accel accel = testing::accel_of(room);
  MeshOptions mesh_options;
  mesh_options.patch_size = 0.34f, mesh_options.element_size = 0.34f;
  RadiosityMesh progressive = build_mesh(room, kGrey, mesh_options);
  RadiosityMesh gathering = progressive;
  SolverOptions options;
  options.near_field_distance = 0.0f;
  options.tolerance = 1e-2f;
  options.delta_lights = {point_light({0.5f, 0.5f, 0.5f}, {1, 1, 1})};
  const SolveStats shot = solve(progressive, &accel, options);
  options.solver = SolverMethod::kGaussSeidel;
  options.tolerance = 1e-3f;
  const SolveStats gathered = solve(gathering, &accel, options);
  ASSERT_TRUE(shot.converged);
  ASSERT_TRUE(gathered.converged);
  double first = 0.0, total = 0.0, total_gathered = 0.0;
  for (size_t p = 0; p < progressive.patches.size(); ++p) {
    const Patch& patch = progressive.patches[p];
    first += static_cast<double>(patch.direct.x * patch.area);
    total += static_cast<double>(patch.radiosity.x * patch.area);
    total_gathered += static_cast<double>(gathering.patches[p].radiosity.x * patch.area);
  }
  EXPECT_GT(first, 0.0);
  EXPECT_NEAR(total, first + 0.5 * static_cast<double>(shot.shot_power.x), 1e-3 * total);
  EXPECT_LT(unshot_fraction(progressive), 1e-2f);
  // 1 % of the input still unshot is at most 0.5 % of the converged power.
  EXPECT_NEAR(total, first / (1.0 - 0.5), 1e-2 * total);
  EXPECT_NEAR(total_gathered, first / (1.0 - 0.5), 1e-2 * total_gathered);
}

}  // namespace
}  // namespace candela::gi::radiosity
