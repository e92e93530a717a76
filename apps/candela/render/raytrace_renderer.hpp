// The ray-tracing renderers of a scene: `--renderer raytrace` (Whitted,
// gi/raytrace/whitted.hpp) and `--renderer pathtrace` (gi/raytrace/
// path_tracer.hpp), over the scene as raytrace_scene.hpp converts it.
//
// Consumes: a scene::Scene and RayTraceOptions.
// Produces: the image as float RGBA, row 0 at the top: Whitted in the
//   rasterizer's display terms (OpenGL colours clamped per hit), the path
//   tracer in linear radiance (HDR; 8-bit outputs tone-map it); and what was
//   built and traced (BVH build time and memory, rays).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "scene/scene.hpp"

namespace candela::render {

enum class RayTracer { kWhitted, kPath };

struct RayTraceOptions {
  RayTracer tracer = RayTracer::kWhitted;
  Vec2i size{0, 0};      // 0: the camera's size
  int thread_count = 0;  // 0: CANDELA_THREADS or all cores
  // Samples per pixel: Whitted 1 = the pixel centre, else stratified
  // jitter; path tracing: paths per pixel (0: 16).
  int samples = 0;
  uint32_t seed = 0;
  int max_depth = 0;  // 0: the tracer's default
  // A progress bar on stderr (core/progress.hpp: only on a terminal, only
  // after a second), advanced by the tiles rendered.
  bool progress = false;
};

struct RayTraceResult {
  ImageRgbaF image;
  size_t triangles = 0, spheres = 0, instances = 0;
  double build_seconds = 0.0, trace_seconds = 0.0;
  size_t bvh_bytes = 0;
  int64_t rays = 0;
  int samples = 1;
  std::vector<std::string> warnings;
};

RayTraceResult render_ray_traced(const scene::Scene& scene, const RayTraceOptions& options);

const char* ray_tracer_name(RayTracer tracer);

}  // namespace candela::render
