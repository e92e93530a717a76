#include "render/radiosity_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/progress.hpp"
#include "core/thread_pool.hpp"
#include "core/transform.hpp"
#include "gi/radiosity/delta_lights.hpp"
#include "gi/radiosity/form_factor.hpp"
#include "gi/radiosity/hemicube.hpp"
#include "gi/radiosity/solution_io.hpp"
#include "gi/raytrace/camera.hpp"
#include "gi/raytrace/random.hpp"
#include "pipeline/pipeline.hpp"
#include "render/raster_renderer.hpp"
#include "render/scene_lights.hpp"
#include "scene/tessellate.hpp"

namespace candela::render {
namespace {

namespace rad = gi::radiosity;
using Clock = std::chrono::steady_clock;

// The scene's point, spot and directional lights as glLight holds them, in
// world space (the radiosity mesh's space).
std::vector<shade::Light> delta_lights(const scene::Scene& scene) {
  std::vector<shade::Light> lights;
  for (const scene::Light& light : scene.lights)
    if (light.type != scene::LightType::kArea)
      lights.push_back(eye_space_light(light, Mat4::identity()));
  return lights;
}

// The same triangles as the ray tracer's BVH, world space, for ray-cast
// visibility.
gi::Accel accel_of(const std::vector<rad::InputTriangle>& triangles) {
  gi::AccelInput input;
  gi::TriangleGeometry geometry;
  for (const rad::InputTriangle& t : triangles) {
    const auto base = static_cast<uint32_t>(geometry.positions.size());
    for (const Vec3& p : t.positions) geometry.positions.push_back(p);
    geometry.triangles.push_back({base, base + 1, base + 2});
  }
  input.meshes.push_back(std::move(geometry));
  input.instances.push_back({});
  return gi::Accel(input);
}

// A bar over the progress towards the tolerance, on a log scale (unshot
// energy falls geometrically).
class SolveBar {
 public:
  SolveBar(bool enabled, float tolerance)
      : progress_("radiosity", kSteps, enabled && Progress::stderr_is_terminal()),
        log_tolerance_(std::log(std::max(tolerance, 1e-12f))) {}
  void update(const rad::SolveProgress& p) {
    const double fraction =
        p.unshot_fraction > 0.0f ? std::log(p.unshot_fraction) / log_tolerance_ : 1.0;
    const auto target = static_cast<int64_t>(std::clamp(fraction, 0.0, 1.0) * kSteps);
    if (target > done_) progress_.advance(target - done_), done_ = target;
  }
  void finish() { progress_.finish(); }

 private:
  static constexpr int64_t kSteps = 1000;
  Progress progress_;
  double log_tolerance_;
  int64_t done_ = 0;
};

std::string info_json(const RadiosityOptions& options, const RadiosityResult& result) {
  char text[512];
  std::snprintf(
      text, sizeof text,
      R"({"patches": %zu, "elements": %zu, "iterations": %d, "unshot": %g, )"
      R"("form_factors": "%s", "solver": "%s", "form_factor_seconds": %.3f, )"
      R"("solve_seconds": %.3f})",
      result.patches, result.elements, result.stats.iterations,
      static_cast<double>(result.stats.unshot_fraction),
      options.solver.form_factors == rad::FormFactorMethod::kRayCast ? "raycast" : "hemicube",
      options.solver.solver == rad::SolverMethod::kGaussSeidel ? "gauss-seidel" : "progressive",
      result.stats.form_factor_seconds, result.stats.solve_seconds);
  return text;
}

// The displayed (Gouraud) radiance at a hit of the display mesh's BVH.
Vec3 radiance_at(const rad::DisplayMesh& mesh, const gi::Hit& hit) {
  const geom::Triangle& t = mesh.triangles[hit.primitive];
  return mesh.radiance[t[0]] * (1.0f - hit.b1 - hit.b2) + mesh.radiance[t[1]] * hit.b1 +
         mesh.radiance[t[2]] * hit.b2;
}

Vec3 triangle_normal(const rad::DisplayMesh& mesh, uint32_t triangle) {
  const geom::Triangle& t = mesh.triangles[triangle];
  return normalize(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                         mesh.positions[t[2]] - mesh.positions[t[0]]));
}

// One pixel's final gather: E + ρ × (the direct light of the emitters and
// of the point, spot and directional lights + the mean displayed radiance
// seen by `grid`² stratified cosine-distributed rays from the visible point).
Vec3 gather_pixel(const rad::DisplayMesh& mesh, const gi::Accel& accel, const gi::Ray& ray,
                  const std::vector<uint32_t>& emitters, std::span<const shade::Light> lights,
                  int grid, float offset, gi::Random& random, Vec3 background) {
  gi::Hit hit;
  if (!accel.intersect(ray, hit)) return background;
  const Vec3 n = triangle_normal(mesh, hit.primitive);
  if (dot(n, ray.direction) >= 0.0f) return radiance_at(mesh, hit);  // a back face, as displayed
  const Vec3 point = ray.origin + ray.direction * hit.t + n * offset;
  const Vec3 u =
      normalize(std::abs(n.x) < 0.6f ? cross(n, Vec3{1, 0, 0}) : cross(n, Vec3{0, 1, 0}));
  const Vec3 v = cross(n, u);
  Vec3 sum{};
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      // Malley's method: uniform on the disk, projected up to the hemisphere.
      const float u1 = (static_cast<float>(i) + random.uniform()) / static_cast<float>(grid);
      const float u2 = (static_cast<float>(j) + random.uniform()) / static_cast<float>(grid);
      const float r = std::sqrt(u1), phi = 2.0f * 3.14159265f * u2;
      const Vec3 direction = u * (r * std::cos(phi)) + v * (r * std::sin(phi)) +
                             n * std::sqrt(std::max(0.0f, 1.0f - u1));
      gi::Hit seen;
      if (!accel.intersect({point, direction, 0.0f, gi::kInfinity}, seen)) continue;
      // Emitters are gathered exactly below, not by chance hits.
      if (dot(triangle_normal(mesh, seen.primitive), direction) < 0.0f &&
          mesh.triangle_emission[seen.primitive] == Vec3{})
        sum += radiance_at(mesh, seen);
    }
  Vec3 direct = rad::delta_lights_radiance(lights, &accel, point, n, offset);
  for (uint32_t e : emitters) {
    const geom::Triangle& t = mesh.triangles[e];
    direct += mesh.triangle_emission[e] *
              rad::ray_cast_form_factor(
                  &accel, point, n,
                  {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]}, 4, offset);
  }
  return mesh.triangle_emission[hit.primitive] +
         mesh.triangle_reflectivity[hit.primitive] *
             (direct + sum / static_cast<float>(grid * grid));
}

}  // namespace

ImageRgbaF final_gather(const rad::DisplayMesh& mesh, const scene::Scene& scene, Vec2i size,
                        int samples, int thread_count) {
  ImageRgbaF image(size.x, size.y, Vec4{scene.background, 1.0f});
  if (mesh.triangle_emission.size() != mesh.triangles.size() || mesh.triangles.empty())
    return display_radiosity(mesh, scene, size, thread_count);
  gi::AccelInput input;
  input.meshes.push_back({mesh.positions, mesh.triangles});
  input.instances.push_back({});
  const gi::Accel accel(input);
  const gi::Aabb bounds = accel.bounds();
  const float offset = length(bounds.max - bounds.min) * 1e-5f;
  gi::WorldCamera camera;
  camera.orthographic = scene.camera.projection == scene::Projection::kOrthographic;
  camera.fov_y = scene.camera.fov_y;
  camera.left = scene.camera.left, camera.right = scene.camera.right;
  camera.bottom = scene.camera.bottom, camera.top = scene.camera.top;
  camera.size = size;
  const Mat4 eye_to_world = inverse(view_matrix(scene.camera));
  const int grid = std::max(1, static_cast<int>(std::ceil(std::sqrt(std::max(samples, 1)))));
  std::vector<uint32_t> emitters;
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.triangle_emission[t] != Vec3{}) emitters.push_back(t);
  const std::vector<shade::Light> lights = delta_lights(scene);
  ThreadPool pool(thread_count > 0 ? thread_count : default_thread_count());
  pool.parallel_for(size.y, [&](int64_t row) {
    const int y = size.y - 1 - static_cast<int>(row);  // window row; image row 0 is the top
    for (int x = 0; x < size.x; ++x) {
      gi::Random random(
          static_cast<uint64_t>(row) * static_cast<uint64_t>(size.x) + static_cast<uint64_t>(x), 7);
      const gi::Ray eye =
          gi::primary_ray(camera, {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f});
      const gi::Ray world{transform_point(eye_to_world, eye.origin).xyz(),
                          transform_vector(eye_to_world, eye.direction), 0.0f, gi::kInfinity};
      image.at(x, static_cast<int>(row)) = {gather_pixel(mesh, accel, world, emitters, lights, grid,
                                                         offset, random, scene.background),
                                            1.0f};
    }
  });
  return image;
}

std::string radiosity_summary(const RadiosityOptions& options, const RadiosityResult& result) {
  char what[512];
  if (result.loaded) {
    std::snprintf(what, sizeof what, "radiosity, solution %s, %zu triangles, display %.1f ms",
                  options.load_path.c_str(), result.display_triangles,
                  result.display_seconds * 1e3);
    return what;
  }
  const rad::SolveStats& stats = result.stats;
  std::snprintf(
      what, sizeof what,
      "radiosity %s %s, %zu patches, %zu elements (%d refined), %d iterations, "
      "%.2f %% unshot, form factors %.1f ms, solve %.1f ms, display %.1f ms%s",
      options.solver.solver == rad::SolverMethod::kGaussSeidel ? "gauss-seidel" : "progressive",
      options.solver.form_factors == rad::FormFactorMethod::kRayCast ? "raycast" : "hemicube",
      result.patches, result.elements, stats.elements_refined, stats.iterations,
      static_cast<double>(stats.unshot_fraction) * 100.0, stats.form_factor_seconds * 1e3,
      stats.solve_seconds * 1e3, result.display_seconds * 1e3,
      options.final_gather_samples > 0 ? " (final gather)" : "");
  return what;
}

void radiosity_input(const scene::Scene& scene, std::vector<rad::InputTriangle>& triangles,
                     std::vector<rad::SurfaceMaterial>& materials) {
  for (const scene::Material& m : scene.materials)
    materials.push_back({m.phong.emission.xyz(), m.reflectivity});
  for (const scene::Object& object : scene.objects) {
    const geom::Mesh mesh = scene::tessellate(object.shape);
    const Mat3 normal_matrix = inverse_transpose(object.transform);
    for (const geom::Triangle& t : mesh.triangles) {
      rad::InputTriangle input;
      for (int k = 0; k < 3; ++k) {
        input.positions[k] = transform_point(object.transform, mesh.positions[t[k]]).xyz();
        input.normals[k] = normalize(normal_matrix * mesh.normals[t[k]]);
      }
      input.material = static_cast<uint32_t>(object.material);
      triangles.push_back(input);
    }
  }
}

Result<rad::DisplayMesh> solve_radiosity(const scene::Scene& scene, const RadiosityOptions& options,
                                         RadiosityResult& result) {
  std::vector<rad::InputTriangle> triangles;
  std::vector<rad::SurfaceMaterial> materials;
  radiosity_input(scene, triangles, materials);
  rad::RadiosityMesh mesh = rad::build_mesh(triangles, materials, options.mesh);
  if (options.mesh.patch_size > 0.0f && mesh.patch_size > options.mesh.patch_size * 1.001f)
    result.warnings.push_back("patch and element sizes raised to " +
                              std::to_string(mesh.patch_size) + " and " +
                              std::to_string(mesh.element_size) + " to stay within " +
                              std::to_string(options.mesh.max_elements) + " elements");
  if (mesh.elements.size() > rad::kMaxItems)
    return Error{"the mesh has " + std::to_string(mesh.elements.size()) +
                 " elements, more than the hemicube's item buffer holds: raise --patch-size"};
  if (options.solver.solver == rad::SolverMethod::kGaussSeidel &&
      mesh.patches.size() > rad::kMaxGaussSeidelPatches)
    return Error{"Gauss-Seidel keeps a patches x patches matrix; " +
                 std::to_string(mesh.patches.size()) + " patches is more than " +
                 std::to_string(rad::kMaxGaussSeidelPatches) +
                 ": raise --patch-size or use --solver progressive"};
  const gi::Accel accel = accel_of(triangles);
  rad::SolverOptions solver = options.solver;
  if (solver.thread_count <= 0) solver.thread_count = options.thread_count;
  solver.delta_lights = delta_lights(scene);
  SolveBar bar(options.progress, solver.tolerance);
  const auto user_progress = solver.progress;
  solver.progress = [&bar, &user_progress](const rad::SolveProgress& p) {
    bar.update(p);
    if (user_progress) user_progress(p);
  };
  result.stats = rad::solve(mesh, &accel, solver);
  bar.finish();
  result.patches = mesh.patches.size();
  result.elements = rad::leaf_elements(mesh).size();
  if (!result.stats.converged)
    result.warnings.push_back("stopped after " + std::to_string(result.stats.iterations) +
                              " iterations with " +
                              std::to_string(result.stats.unshot_fraction * 100.0f) +
                              " % unshot (the ambient term shows the rest)");
  rad::DisplayMesh display = rad::build_display_mesh(mesh, rad::ambient_radiance(mesh));
  if (!options.save_path.empty()) {
    const Status saved = rad::save_solution(options.save_path, display, info_json(options, result));
    if (!saved) return Error{saved.error()};
  }
  return display;
}

ImageRgbaF display_radiosity(const rad::DisplayMesh& mesh, const scene::Scene& scene, Vec2i size,
                             int thread_count) {
  ImageRgbaF image(size.x, size.y, Vec4{0, 0, 0, 0});
  // The pipeline's colours live in [0, 1]: radiance is drawn divided by its
  // largest value and multiplied back (the float target keeps it exact).
  float scale = 0.0f;
  for (const Vec3& r : mesh.radiance) scale = std::max({scale, r.x, r.y, r.z});
  if (!(scale > 0.0f) || !std::isfinite(scale)) scale = 1.0f;
  const Mat4 view = view_matrix(scene.camera);
  scene::Bounds bounds;
  for (const Vec3& p : mesh.positions) bounds.add(p);
  float near = 0, far = 0;
  clip_distances(scene, bounds, view, near, far);
  std::vector<pipeline::VertexInput> vertices;
  vertices.reserve(mesh.triangles.size() * 3);
  for (const geom::Triangle& t : mesh.triangles)
    for (uint32_t index : t) {
      pipeline::VertexInput v;
      v.position = {mesh.positions[index], 1.0f};
      v.color = {mesh.radiance[index] / scale, 1.0f};
      vertices.push_back(v);
    }
  pipeline::Framebuffer framebuffer;
  framebuffer.color = {image.data(), size.x, size.y, 0, false, pipeline::ColorFormat::kRgbaFloat};
  framebuffer.depth.width = size.x, framebuffer.depth.height = size.y, framebuffer.depth.bits = 24;
  framebuffer.depth.values.assign(image.size(), (1u << 24) - 1u);
  pipeline::DrawState state;
  state.modelview = view;
  state.projection = projection_matrix(scene.camera, size, near, far);
  state.viewport = {0, 0, size.x, size.y, 0.0, 1.0};
  state.shade_model = pipeline::ShadeModel::kSmooth;
  state.depth_test_enabled = true;
  pipeline::Pipeline pipeline(thread_count);
  pipeline.draw(state, pipeline::Primitive::kTriangles, vertices, framebuffer);
  pipeline.finish();
  for (size_t i = 0; i < image.size(); ++i) {
    Vec4& pixel = image.data()[i];
    pixel = pixel.w > 0.0f ? Vec4{pixel.xyz() * scale, 1.0f} : Vec4{scene.background, 1.0f};
  }
  return image;
}

Result<RadiosityResult> render_radiosity(const scene::Scene& scene,
                                         const RadiosityOptions& options) {
  RadiosityResult result;
  Result<rad::DisplayMesh> mesh = Error{""};
  if (!options.load_path.empty()) {
    mesh = rad::load_solution(options.load_path);
    result.loaded = true;
  } else {
    mesh = solve_radiosity(scene, options, result);
  }
  if (!mesh) return Error{mesh.error()};
  result.display_triangles = mesh->triangles.size();
  const auto started = Clock::now();
  const Vec2i size = options.size.x > 0 ? options.size : scene.camera.size;
  if (options.final_gather_samples > 0 && mesh->triangle_emission.size() != mesh->triangles.size())
    result.warnings.push_back(
        "a loaded solution has no materials: --final-gather needs a solve; shown without it");
  result.image = options.final_gather_samples > 0
                     ? final_gather(mesh.value(), scene, size, options.final_gather_samples,
                                    options.thread_count)
                     : display_radiosity(mesh.value(), scene, size, options.thread_count);
  result.display_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace candela::render
