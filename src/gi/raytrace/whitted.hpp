// The Whitted ray tracer (T. Whitted, "An Improved Illumination Model for
// Shaded Display", CACM 23(6), 1980): at each hit, the local OpenGL
// lighting of shade/lighting.hpp — the one function the rasterizer calls —
// with each light's diffuse and specular terms scaled by its visibility
// (hard shadows for point, spot and directional lights; the visible
// fraction of stratified samples for an area light: soft shadows), plus
// mirror reflection and refraction (Snell's law, total internal reflection,
// exact dielectric Fresnel) traced recursively to a depth limit.
//
// Consumes: a RayScene (ray_scene.hpp) and WhittedOptions.
// Produces: colours in the rasterizer's terms (the local term clamped to
//   [0, 1] as OpenGL clamps, reflection and refraction added on top).
//
// How it matches the rasterizer: lighting in eye space with a local viewer
// and two-sided lighting (the back face uses −n, front = back material),
// the first shade::kMaxLights lights, an area light lit as a point light at
// its centre. With no shadows cast, no reflectance and no transmittance the
// image is the rasterizer's per-fragment Phong image up to edge pixels.
// A light's own ambient term a_cm·a_cli is never shadowed (it models
// light scattered by the room, not light arriving directly).
// Secondary rays see highlights from their own origin: the lights and the
// point are moved so the ray's origin is the eye of the local viewer.
#pragma once

#include <cstdint>
#include <functional>

#include "core/image.hpp"
#include "gi/raytrace/random.hpp"
#include "gi/raytrace/ray_scene.hpp"

namespace candela::gi {

struct WhittedOptions {
  int max_depth = 6;           // primary hit = depth 0; rays beyond return black
  int area_light_samples = 4;  // per side: 4 × 4 stratified shadow rays per area light
  int samples = 1;             // per pixel: 1 = the pixel centre, else stratified jitter
  uint32_t seed = 0;
  int thread_count = 0;             // 0: CANDELA_THREADS or all cores
  std::function<void()> tile_done;  // optional: after each tile (tile_render.hpp), any thread
  bool shadows = true;
};

struct TraceCounters {
  int64_t rays = 0;  // primary + secondary + shadow
};

// The radiance along one ray (eye space).
Vec3 trace_whitted(const RayScene& scene, const Ray& ray, int depth, const WhittedOptions& options,
                   Random& random, TraceCounters& counters);

struct RenderResult {
  ImageRgbaF image;
  int64_t rays = 0;
  int64_t non_finite_pixels = 0;  // replaced by black
};

RenderResult render_whitted(const RayScene& scene, const WhittedOptions& options);

// The pixel loop both integrators share: `samples` stratified primary rays
// per pixel, each traced by `radiance`, averaged over `samples`; with
// `drop_non_finite` a NaN or infinite sample adds nothing (the path
// tracer's rule: one bad path must not blacken its pixel). Tiles, threads
// and random streams as tile_render.hpp.
using RadianceFunction =
    std::function<Vec3(const Ray& ray, Random& random, TraceCounters& counters)>;
RenderResult render_primary_samples(const RayScene& scene, int samples, int thread_count,
                                    uint32_t seed, bool drop_non_finite,
                                    const std::function<void()>& tile_done,
                                    const RadianceFunction& radiance);

// The stratified sub-pixel offset in [0, 1)² of sample `index` of `count`:
// cell index of a ⌈√count⌉² grid, jittered in the cell; (½, ½) for count 1.
Vec2 stratified_pixel_sample(int index, int count, Random& random);

}  // namespace candela::gi
