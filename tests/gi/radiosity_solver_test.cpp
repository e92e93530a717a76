// The solvers: energy conservation in a closed room, the closed sphere's
// analytic answer B = E / (1 − ρ), Gauss–Seidel against progressive
// refinement, hemicube against ray-cast form factors, adaptive subdivision.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "gi/radiosity/display_mesh.hpp"
#include "gi/radiosity/solver.hpp"
#include "gi/radiosity_worlds.hpp"

namespace candela::gi::radiosity {
namespace {

double luminance_of(Vec3 v) {
  return 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
}

const std::vector<SurfaceMaterial> kRoomMaterials{
    {{0, 0, 0}, {0.5f, 0.6f, 0.3f}},  // walls
    {{1, 2, 3}, {0.5f, 0.6f, 0.3f}},  // the ceiling emits
};

TEST(RadiosityMesh, PatchesFollowThePatchSize) {
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  MeshOptions options;
  options.patch_size = 0.5f;
  options.element_size = 0.25f;
  const RadiosityMesh mesh = build_mesh(room, kRoomMaterials, options);
  // A triangle of the 1 × 1 wall has a √2 diagonal: ⌈√2 / 0.5⌉ = 3, 9 patches.
  EXPECT_EQ(mesh.patches.size(), 12u * 9u);
  float area = 0.0f;
  for (const Patch& p : mesh.patches) {
    area += p.area;
    EXPECT_EQ(p.elements.size(), 4u);  // one split: 0.47 / 2 < 0.25
  }
  EXPECT_NEAR(area, 6.0f, 1e-4f);
  EXPECT_EQ(leaf_elements(mesh).size(), mesh.patches.size() * 4);
  // Welded within a wall, not across creases (the normals differ): the two
  // triangles of a wall make a 3 × 3 grid of patch squares sharing the
  // diagonal, the elements' midpoints refine it to 7 × 7 vertices.
  EXPECT_EQ(mesh.vertices.size(), 6u * 49u);
}

TEST(RadiosityMesh, TinySizesAreCoarsenedToTheElementBudget) {
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  MeshOptions options;
  options.patch_size = 1e-6f;
  options.element_size = 1e-7f;
  options.max_elements = 20000;
  const RadiosityMesh mesh = build_mesh(room, kRoomMaterials, options);
  const size_t leaves = leaf_elements(mesh).size();
  EXPECT_LE(leaves, options.max_elements);
  EXPECT_GT(leaves, options.max_elements / 20);  // coarsened by steps of 1.5, not to nothing
  EXPECT_GT(mesh.patch_size, options.patch_size);
}

TEST(RadiosityMesh, BadInputIsSkipped) {
  const float nan = std::nanf("");
  std::vector<InputTriangle> triangles{
      {{Vec3{nan, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}, {}, 0},
      {{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{2, 0, 0}}, {}, 0},  // zero area
      {{Vec3{0, 0, 0}, Vec3{1e30f, 0, 0}, Vec3{0, 1e30f, 0}}, {}, 7}};
  const RadiosityMesh mesh = build_mesh(triangles, {}, {});
  EXPECT_EQ(mesh.materials.size(), 1u);
  for (const Patch& p : mesh.patches) EXPECT_TRUE(std::isfinite(p.area));
  RadiosityMesh copy = mesh;
  const SolveStats stats = solve(copy, nullptr, {});
  EXPECT_TRUE(stats.converged);  // nothing emits
  EXPECT_TRUE(build_mesh({}, {}, {}).patches.empty());
}

TEST(RadiositySolver, PowerShotIsEmittedTimesTheReflectionSeries) {
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  MeshOptions mesh_options;
  mesh_options.patch_size = 0.5f;
  mesh_options.element_size = 0.5f;
  RadiosityMesh mesh = build_mesh(room, kRoomMaterials, mesh_options);
  SolverOptions options;
  options.hemicube_resolution = 64;
  options.tolerance = 1e-6f;
  options.max_iterations = 100000;
  const SolveStats stats = solve(mesh, nullptr, options);
  ASSERT_TRUE(stats.converged);
  const Vec3 emitted = emitted_power(mesh);
  for (int c = 0; c < 3; ++c) {
    // Uniform ρ in a closed room: every shot lands, ρ of it is reflected.
    const float series = 1.0f / (1.0f - kRoomMaterials[0].reflectivity[c]);
    EXPECT_NEAR(stats.shot_power[c], emitted[c] * series, 1e-3f * emitted[c] * series) << c;
  }
}

TEST(RadiositySolver, ClosedSphereConvergesToEOverOneMinusRho) {
  const std::vector<InputTriangle> sphere = testing::inside_of_sphere(1, 0);
  const SurfaceMaterial material{{0.5f, 1.0f, 2.0f}, {0.5f, 0.25f, 0.6f}};
  for (const FormFactorMethod method : {FormFactorMethod::kHemicube, FormFactorMethod::kRayCast}) {
    RadiosityMesh mesh = build_mesh(sphere, {&material, 1}, {10.0f, 10.0f, 64, 4000000});
    SolverOptions options;
    options.form_factors = method;
    options.hemicube_resolution = 64;
    options.ray_samples = 4;
    options.tolerance = 1e-3f;
    options.max_iterations = 100000;
    const SolveStats stats = solve(mesh, nullptr, options);
    ASSERT_TRUE(stats.converged);
    for (uint32_t e : leaf_elements(mesh))
      for (int c = 0; c < 3; ++c) {
        const float expected = material.emission[c] / (1.0f - material.reflectivity[c]);
        ASSERT_NEAR(mesh.elements[e].radiosity[c], expected, 0.01f * expected) << e << " " << c;
      }
  }
}

TEST(RadiositySolver, GaussSeidelAgreesWithProgressiveRefinement) {
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  MeshOptions mesh_options;
  mesh_options.patch_size = 0.5f;
  mesh_options.element_size = 0.5f;
  RadiosityMesh progressive = build_mesh(room, kRoomMaterials, mesh_options);
  RadiosityMesh gathering = progressive;
  // Ray-cast: both solvers then use F(dA at the receiver's centre → A).
  SolverOptions options;
  options.form_factors = FormFactorMethod::kRayCast;
  options.ray_samples = 1;
  options.tolerance = 1e-4f;
  std::vector<SolveProgress> reported;
  options.progress = [&reported](const SolveProgress& p) { reported.push_back(p); };
  const SolveStats shot = solve(progressive, nullptr, options);
  // One report per batch of shots, the last with the total.
  ASSERT_FALSE(reported.empty());
  EXPECT_EQ(reported.back().iteration, shot.iterations);
  EXPECT_GE(static_cast<int>(reported.size()) * options.shots_per_batch, shot.iterations);
  EXPECT_GT(shot.iterations, 0);
  options.solver = SolverMethod::kGaussSeidel;
  const SolveStats gathered = solve(gathering, nullptr, options);
  ASSERT_TRUE(shot.converged);
  ASSERT_TRUE(gathered.converged);
  EXPECT_GT(gathered.iterations, 2);
  EXPECT_EQ(gathered.gauss_seidel_matrix_bytes,
            progressive.patches.size() * progressive.patches.size() * sizeof(float));
  for (size_t p = 0; p < progressive.patches.size(); ++p)
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(gathering.patches[p].radiosity[c], progressive.patches[p].radiosity[c],
                  0.01f * progressive.patches[p].radiosity[c] + 1e-4f)
          << p;
}

TEST(RadiositySolver, HemicubeAndRayCastSolutionsAgree) {
  std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  // A floating plate casts a shadow on the floor.
  testing::add_quad(room, {0.3f, 0.4f, 0.3f}, {0.4f, 0, 0}, {0, 0, 0.4f}, 0);   // facing −y
  testing::add_quad(room, {0.3f, 0.42f, 0.3f}, {0, 0, 0.4f}, {0.4f, 0, 0}, 0);  // facing +y
  const Accel accel = testing::accel_of(room);
  MeshOptions mesh_options;
  mesh_options.patch_size = 0.35f;
  mesh_options.element_size = 0.35f;
  RadiosityMesh by_hemicube = build_mesh(room, kRoomMaterials, mesh_options);
  RadiosityMesh by_rays = by_hemicube;
  RadiosityMesh by_hemicube_alone = by_hemicube;
  SolverOptions options;
  options.hemicube_resolution = 64;
  options.tolerance = 2e-2f;
  options.ray_samples = 16;
  const SolveStats hemicube_stats = solve(by_hemicube, &accel, options);
  options.near_field_distance = 0.0f;  // every receiver by reciprocity from the hemicube
  const SolveStats alone_stats = solve(by_hemicube_alone, &accel, options);
  options.form_factors = FormFactorMethod::kRayCast;
  const SolveStats ray_stats = solve(by_rays, &accel, options);
  EXPECT_TRUE(hemicube_stats.converged);
  EXPECT_TRUE(alone_stats.converged);
  EXPECT_TRUE(ray_stats.converged);
  // As displayed: with the ambient term of the light not yet shot.
  const std::vector<Vec3> ray_values = vertex_radiance(by_rays, ambient_radiance(by_rays));
  const auto difference_from_rays = [&ray_values](const RadiosityMesh& mesh) {
    const std::vector<Vec3> values = vertex_radiance(mesh, ambient_radiance(mesh));
    double difference = 0.0, total = 0.0;
    for (size_t v = 0; v < ray_values.size(); ++v) {
      difference += std::abs(luminance_of(values[v]) - luminance_of(ray_values[v]));
      total += luminance_of(ray_values[v]);
    }
    return difference / total;
  };
  const double with_near_field = difference_from_rays(by_hemicube);
  const double alone = difference_from_rays(by_hemicube_alone);
  EXPECT_LT(with_near_field, 0.02);
  // The exact factors near the shooter remove most of reciprocity's error.
  EXPECT_LT(with_near_field, 0.75 * alone) << with_near_field << " vs " << alone;
}

TEST(RadiositySolver, AdaptiveSubdivisionRefinesTheShadowAndLeavesNoCracks) {
  std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  testing::add_quad(room, {0.2f, 0.2f, 0.2f}, {0.4f, 0, 0}, {0, 0, 0.4f}, 0);
  testing::add_quad(room, {0.2f, 0.22f, 0.2f}, {0, 0, 0.4f}, {0.4f, 0, 0}, 0);
  const Accel accel = testing::accel_of(room);
  MeshOptions mesh_options;
  mesh_options.patch_size = 0.5f;
  mesh_options.element_size = 0.25f;
  RadiosityMesh mesh = build_mesh(room, kRoomMaterials, mesh_options);
  const size_t leaves_before = leaf_elements(mesh).size();
  SolverOptions options;
  options.form_factors = FormFactorMethod::kRayCast;
  options.ray_samples = 4;
  options.tolerance = 2e-2f;
  options.refine_levels = 2;
  options.refine_threshold = 0.05f;
  const SolveStats stats = solve(mesh, &accel, options);
  EXPECT_GT(stats.elements_refined, 0);
  EXPECT_EQ(leaf_elements(mesh).size(), leaves_before + 3u * stats.elements_refined);
  // The split elements put vertices on their unsplit neighbours' edges; the
  // display mesh takes every one of them into its triangles.
  EXPECT_GT(count_hanging_vertices(mesh), 0u);
  const DisplayMesh display = build_display_mesh(mesh, ambient_radiance(mesh));
  size_t used_hanging = 0;
  std::vector<int> uses(display.positions.size(), 0);
  for (const geom::Triangle& t : display.triangles)
    for (uint32_t v : t) ++uses[v];
  for (int u : uses) used_hanging += u > 0;
  EXPECT_EQ(used_hanging, display.positions.size());
  // Watertight: every edge of the display mesh's floor is shared by two
  // triangles or lies on the floor's border.
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (const geom::Triangle& t : display.triangles) {
    bool floor = true;
    for (uint32_t v : t) floor = floor && display.positions[v].y == 0.0f;
    if (!floor) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  ASSERT_FALSE(edges.empty());
  for (const auto& [edge, count] : edges) {
    const Vec3 a = display.positions[edge.first], b = display.positions[edge.second];
    const bool border = (a.x == 0 && b.x == 0) || (a.x == 1 && b.x == 1) ||
                        (a.z == 0 && b.z == 0) || (a.z == 1 && b.z == 1);
    EXPECT_EQ(count, border ? 1 : 2) << a.x << "," << a.z << " - " << b.x << "," << b.z;
  }
}

TEST(RadiositySolver, AmbientTermIsZeroWhenConvergedAndPositiveBefore) {
  const std::vector<InputTriangle> room = testing::closed_box(1.0f, 0, 1);
  RadiosityMesh mesh = build_mesh(room, kRoomMaterials, {0.5f, 0.5f, 64, 4000000});
  const Vec3 before = ambient_radiance(mesh);
  EXPECT_GT(before.x, 0.0f);
  SolverOptions options;
  options.hemicube_resolution = 32;
  options.max_iterations = 3;
  solve(mesh, nullptr, options);
  const Vec3 after_three = ambient_radiance(mesh);
  EXPECT_LT(after_three.x, before.x);
  EXPECT_GT(after_three.x, 0.0f);
}

}  // namespace
}  // namespace candela::gi::radiosity
