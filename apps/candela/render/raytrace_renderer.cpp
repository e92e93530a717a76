#include "render/raytrace_renderer.hpp"

#include <chrono>
#include <mutex>

#include "core/progress.hpp"
#include "gi/raytrace/path_tracer.hpp"
#include "gi/raytrace/ray_scene.hpp"
#include "gi/raytrace/tile_render.hpp"
#include "gi/raytrace/whitted.hpp"
#include "render/raytrace_scene.hpp"

namespace candela::render {

const char* ray_tracer_name(RayTracer tracer) {
  return tracer == RayTracer::kPath ? "pathtrace" : "raytrace";
}

RayTraceResult render_ray_traced(const scene::Scene& scene, const RayTraceOptions& options) {
  RayTraceResult result;
  const gi::World world = ray_tracing_world(scene, options.size, &result.warnings);
  const gi::RayScene ray_scene(world);
  const gi::AccelStats& stats = ray_scene.accel().stats();
  result.triangles = stats.triangles;
  result.spheres = stats.spheres;
  result.instances = stats.instances;
  result.build_seconds = stats.build_seconds;
  result.bvh_bytes = stats.memory_bytes;
  const auto started = std::chrono::steady_clock::now();
  Progress progress(ray_tracer_name(options.tracer), gi::tile_count(world.camera.size),
                    options.progress && Progress::stderr_is_terminal());
  // Progress is advanced from the worker threads: one at a time.
  std::mutex progress_mutex;
  const auto tile_done = [&progress, &progress_mutex] {
    const std::lock_guard lock(progress_mutex);
    progress.advance();
  };
  gi::RenderResult rendered;
  if (options.tracer == RayTracer::kPath) {
    gi::PathOptions path;
    path.samples = options.samples > 0 ? options.samples : 16;
    if (options.max_depth > 0) path.max_depth = options.max_depth;
    path.seed = options.seed;
    path.thread_count = options.thread_count;
    path.tile_done = tile_done;
    result.samples = path.samples;
    rendered = gi::render_path(ray_scene, path);
  } else {
    gi::WhittedOptions whitted;
    whitted.samples = options.samples > 0 ? options.samples : 1;
    if (options.max_depth > 0) whitted.max_depth = options.max_depth;
    whitted.seed = options.seed;
    whitted.thread_count = options.thread_count;
    whitted.tile_done = tile_done;
    result.samples = whitted.samples;
    rendered = gi::render_whitted(ray_scene, whitted);
  }
  progress.finish();
  result.trace_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result.image = std::move(rendered.image);
  result.rays = rendered.rays;
  if (rendered.non_finite_pixels > 0)
    result.warnings.push_back(std::to_string(rendered.non_finite_pixels) +
                              " pixels were not finite and were written black");
  return result;
}

}  // namespace candela::render
