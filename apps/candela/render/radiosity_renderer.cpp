#include "render/radiosity_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/progress.hpp"
#include "core/transform.hpp"
#include "gi/radiosity/hemicube.hpp"
#include "gi/radiosity/solution_io.hpp"
#include "pipeline/pipeline.hpp"
#include "render/raster_renderer.hpp"
#include "scene/tessellate.hpp"

namespace candela::render {
namespace {

namespace rad = gi::radiosity;
using Clock = std::chrono::steady_clock;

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

}  // namespace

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
  size_t delta_lights = 0;
  for (const scene::Light& light : scene.lights)
    delta_lights += light.type != scene::LightType::kArea;
  if (delta_lights > 0)
    result.warnings.push_back(std::to_string(delta_lights) +
                              " point, spot or directional lights have no area: radiosity "
                              "lights with emissive surfaces (area lights) only");
  rad::RadiosityMesh mesh = rad::build_mesh(triangles, materials, options.mesh);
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
  float nearest = 1e30f, farthest = 0.0f;
  for (const Vec3& p : mesh.positions) {
    const float depth = -transform_point(view, p).z;
    nearest = std::min(nearest, depth), farthest = std::max(farthest, depth);
  }
  float far = scene.camera.far > 0.0f ? scene.camera.far
                                      : (farthest > 0.0f ? farthest * 1.01f + 1e-3f : 100.0f);
  float near =
      scene.camera.near > 0.0f ? scene.camera.near : std::max(nearest * 0.99f, far * 1e-4f);
  if (near >= far) near = far * 1e-4f;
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
  result.image = display_radiosity(mesh.value(), scene, size, options.thread_count);
  result.display_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

}  // namespace candela::render
