// The radiosity renderer of the Cornell box against the path tracer: the
// radiance leaving points on the walls, floor and ceiling, path traced with
// many paths per point (cheap: a few points, not a converged image) and
// read from the radiosity solution's display mesh (Gouraud-interpolated as
// the image shows it) — mean relative error ≤ 5 %. Both renderers see the
// same scene: Lambert walls of ρ = the diffuse colour, the light quad's
// emission as radiance.
#include "render/radiosity_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/transform.hpp"
#include "gi/raytrace/path_tracer.hpp"
#include "gi/raytrace/ray_scene.hpp"
#include "render/raster_renderer.hpp"
#include "render/raytrace_scene.hpp"
#include "scene/scene_reader.hpp"

namespace candela::render {
namespace {

namespace rad = gi::radiosity;

double luminance(Vec3 v) {
  return 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
}

// The display mesh's radiance at world point p on a surface of normal n:
// the Gouraud interpolation in the triangle containing it.
Vec3 displayed_radiance(const rad::DisplayMesh& mesh, Vec3 p, Vec3 n) {
  for (const geom::Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const Vec3 normal = cross(b - a, c - a);
    const float area2 = length(normal);
    if (!(area2 > 0.0f) || dot(normal / area2, n) < 0.99f) continue;
    if (std::abs(dot(p - a, normal / area2)) > 0.5f) continue;  // not in its plane (mm)
    const float wa = dot(cross(c - b, p - b), normal) / (area2 * area2);
    const float wb = dot(cross(a - c, p - c), normal) / (area2 * area2);
    const float wc = 1.0f - wa - wb;
    if (wa < -1e-4f || wb < -1e-4f || wc < -1e-4f) continue;
    return mesh.radiance[t[0]] * wa + mesh.radiance[t[1]] * wb + mesh.radiance[t[2]] * wc;
  }
  return {-1, -1, -1};
}

// The mean relative error of the radiosity solution of the Cornell box
// `box` (its walls as the OBJ has them, any lights) against the path tracer
// at ten points of the walls, floor and ceiling; each within 15 %.
double mean_error_against_the_path_tracer(const scene::Scene& box, float patch_size,
                                          float element_size, int refine_levels) {
  RadiosityOptions options;
  options.mesh.patch_size = patch_size;
  options.mesh.element_size = element_size;
  options.solver.refine_levels = refine_levels;
  options.solver.tolerance = 0.02f;
  options.solver.form_factors = rad::FormFactorMethod::kRayCast;
  options.solver.ray_samples = 4;
  RadiosityResult result;
  Result<rad::DisplayMesh> mesh = solve_radiosity(box, options, result);
  EXPECT_TRUE(mesh.ok()) << mesh.error();
  if (!mesh.ok()) return 1.0;
  EXPECT_TRUE(result.stats.converged);

  // The path tracer in eye space, as the CLI sets it up.
  const gi::World world = ray_tracing_world(box, {16, 16});
  const gi::RayScene traced(world);
  const Mat4 view = view_matrix(box.camera);
  struct Probe {
    Vec3 point, normal;
  };
  // Away from edges and the blocks' contact shadows, where 110 mm patches
  // cannot follow the light.
  // A point of a wall's first triangle (as the OBJ gives it, wound
  // counter-clockwise seen from inside) by barycentric weights.
  const auto on = [](Vec3 a, Vec3 b, Vec3 c, float wb, float wc) {
    return Probe{a * (1.0f - wb - wc) + b * wb + c * wc, normalize(cross(b - a, c - a))};
  };
  const Vec3 red[3] = {{552.8f, 0, 0}, {549.6f, 0, 559.2f}, {556, 548.8f, 559.2f}};
  const Vec3 green[3] = {{0, 0, 559.2f}, {0, 0, 0}, {0, 548.8f, 0}};
  // Away from edges, the blocks and their contact shadows, where coarse
  // patches cannot follow the light.
  const std::vector<Probe> probes{
      {{480, 0, 120}, {0, 1, 0}},
      {{150, 0, 460}, {0, 1, 0}},  // floor
      {{150, 548.8f, 120}, {0, -1, 0}},
      {{420, 548.8f, 450}, {0, -1, 0}},  // ceiling
      {{280, 300, 559.2f}, {0, 0, -1}},
      {{100, 450, 559.2f}, {0, 0, -1}},  // back
      on(red[0], red[1], red[2], 0.15f, 0.2f),
      on(red[0], red[1], red[2], 0.1f, 0.45f),  // red (left)
      on(green[0], green[1], green[2], 0.5f, 0.3f),
      on(green[0], green[1], green[2], 0.2f, 0.4f),  // green (right)
  };
  gi::PathOptions path;
  gi::TraceCounters counters;
  double error_sum = 0.0;
  for (size_t k = 0; k < probes.size(); ++k) {
    const Probe& probe = probes[k];
    Vec3 radiosity = displayed_radiance(mesh.value(), probe.point, probe.normal);
    EXPECT_GE(radiosity.x, 0.0f) << "probe " << k << " is on no surface";
    // The ray arrives at the point from 10 mm along its normal.
    const Vec3 from = transform_point(view, probe.point + probe.normal * 10.0f).xyz();
    const Vec3 to = transform_point(view, probe.point).xyz();
    gi::Random random(1234, k);
    Vec3 sum{};
    const int paths = 1500;
    for (int i = 0; i < paths; ++i)
      sum += gi::trace_path(traced, {from, normalize(to - from), 0.0f, gi::kInfinity}, path, random,
                            counters);
    const Vec3 reference = sum / static_cast<float>(paths);
    const double relative =
        std::abs(luminance(radiosity) - luminance(reference)) / luminance(reference);
    error_sum += relative;
    EXPECT_LT(relative, 0.15) << result.patches << " patches, " << result.stats.iterations
                              << " iterations, probe " << k << ": radiosity "
                              << luminance(radiosity) << " path traced " << luminance(reference);
  }
  ::testing::Test::RecordProperty("solve_seconds", std::to_string(result.stats.form_factor_seconds +
                                                                  result.stats.solve_seconds));
  return error_sum / static_cast<double>(probes.size());
}

TEST(RadiosityRenderer, CornellBoxMatchesThePathTracerOnTheWalls) {
  Result<scene::LoadedScene> loaded =
      scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/cornell-box.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const double error = mean_error_against_the_path_tracer(loaded->scene, 110.0f, 110.0f, 0);
  EXPECT_LE(error, 0.05);
  RecordProperty("mean_relative_error", std::to_string(error));
}

TEST(RadiosityRenderer, CornellBoxLitByAPointLightMatchesThePathTracer) {
  // The box with its area light (and the light's quad) replaced by a point
  // light under the ceiling: the direct light comes from the delta-light
  // shot, the rest from the solve; the path tracer takes the same light by
  // next-event estimation. A point light's direct light is steep (1/d²,
  // hard shadows): 165 mm patches of 82.5 mm elements, refined twice where
  // steep, follow it (3.2 % here; 110 mm elements unrefined err by 58 % on
  // the ceiling next to the light). The light is placed so that no probe
  // is on the edge of a block's hard shadow.
  Result<scene::LoadedScene> loaded =
      scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/cornell-box.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  scene::Scene box = loaded->scene;
  std::erase_if(box.objects, [&box](const scene::Object& object) {
    return box.materials[object.material].phong.emission.xyz() != Vec3{};
  });
  box.lights.clear();
  scene::Light bulb;
  bulb.type = scene::LightType::kPoint;
  bulb.position = {278.0f, 500.0f, 150.0f};
  bulb.diffuse = Vec3{1.0f, 0.9f, 0.7f} * 40000.0f;
  bulb.attenuation = {0.0f, 0.0f, 1.0f};
  box.lights.push_back(bulb);
  const double error = mean_error_against_the_path_tracer(box, 165.0f, 82.5f, 2);
  EXPECT_LE(error, 0.05);
  RecordProperty("mean_relative_error", std::to_string(error));
}

TEST(RadiosityRenderer, TheImageIsTheDisplayMeshFromTheCamera) {
  Result<scene::LoadedScene> loaded =
      scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/cornell-box.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  RadiosityOptions options;
  options.size = {32, 32};
  options.mesh.patch_size = 300.0f;
  options.solver.tolerance = 0.05f;
  Result<RadiosityResult> result = render_radiosity(loaded->scene, options);
  ASSERT_TRUE(result.ok()) << result.error();
  ASSERT_EQ(result->image.width(), 32);
  // The light's pixels are its emission (HDR, above 1); the walls are lit.
  Vec4 light{};
  for (size_t i = 0; i < result->image.size(); ++i)
    if (result->image.data()[i].x > light.x) light = result->image.data()[i];
  EXPECT_NEAR(light.x, 17.0f, 0.5f);
  EXPECT_NEAR(light.y, 12.0f, 0.5f);
  const Vec4 back_wall = result->image.at(16, 12);
  EXPECT_GT(back_wall.x, 0.05f);
  EXPECT_LT(back_wall.x, 2.0f);
  for (size_t i = 0; i < result->image.size(); ++i)
    ASSERT_TRUE(std::isfinite(result->image.data()[i].x));
}

}  // namespace
}  // namespace candela::render

namespace candela::render {
namespace {

TEST(RadiosityRenderer, FinalGatherAgreesWithTheDisplayedSolutionOnAverage) {
  Result<scene::LoadedScene> loaded =
      scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/cornell-box.json");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  RadiosityOptions options;
  options.mesh.patch_size = 200.0f;
  options.solver.tolerance = 0.02f;
  options.solver.form_factors = gi::radiosity::FormFactorMethod::kRayCast;
  options.solver.ray_samples = 4;
  RadiosityResult result;
  Result<gi::radiosity::DisplayMesh> mesh = solve_radiosity(loaded->scene, options, result);
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  const ImageRgbaF shown = display_radiosity(mesh.value(), loaded->scene, {24, 24}, 1);
  const ImageRgbaF gathered = final_gather(mesh.value(), loaded->scene, {24, 24}, 16, 1);
  // The walls only (the light's pixels are its emission in both).
  double shown_sum = 0.0, gathered_sum = 0.0;
  for (size_t i = 0; i < shown.size(); ++i) {
    ASSERT_TRUE(std::isfinite(gathered.data()[i].x));
    if (shown.data()[i].x > 2.0f) continue;
    shown_sum += luminance(shown.data()[i].xyz());
    gathered_sum += luminance(gathered.data()[i].xyz());
  }
  EXPECT_GT(shown_sum, 0.0);
  EXPECT_NEAR(gathered_sum / shown_sum, 1.0, 0.1);
  // A loaded solution has no materials: the final gather falls back to the display.
  gi::radiosity::DisplayMesh bare = mesh.value();
  bare.triangle_emission.clear();
  bare.triangle_reflectivity.clear();
  EXPECT_EQ(final_gather(bare, loaded->scene, {24, 24}, 16, 1), shown);
}

}  // namespace
}  // namespace candela::render
