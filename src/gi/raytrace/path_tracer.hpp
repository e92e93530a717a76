// The path tracer: an unbiased Monte Carlo estimator of the rendering
// equation (Kajiya, "The Rendering Equation", SIGGRAPH 1986), with
// next-event estimation toward area lights combined with BSDF sampling by
// multiple importance sampling (Veach & Guibas, SIGGRAPH 1995, the power
// heuristic) and Russian roulette (Arvo & Kirk 1990).
//
// Consumes: a RayScene (ray_scene.hpp) and PathOptions.
// Produces: linear radiance (HDR: not clamped), per pixel the mean of
//   `samples` paths through stratified sub-pixel positions.
//
// Materials, made energy-conserving from the scene's terms (SurfaceMaterial):
// - Lambert diffuse kd/π with kd = the OpenGL diffuse colour;
// - a normalised Phong lobe ks·(n + 2)/(2π)·cos^n α (Lafortune & Willems,
//   "Using the modified Phong reflectance model for physically based
//   rendering", 1994), α between the mirror direction and the light,
//   ks = the specular colour, n = the shininess;
// - a perfect mirror of colour `reflectance`;
// - glass: a smooth dielectric of index `ior` (exact Fresnel, total
//   internal reflection) tinted by `transmittance`.
// If the lobes' albedos kd + ks + reflectance + transmittance exceed 1 in a
// channel they are scaled down together, so no surface creates energy.
// Emitters: a surface's OpenGL emission is its radiance (front face only);
// an area light is its emitting quad (the scene's emissive quad object),
// sampled by next-event estimation. Point, spot and directional lights are
// delta lights sampled by next-event estimation only, with the OpenGL
// attenuation and spot factor; their intensity is π·diffuse so a white
// Lambert surface facing one receives what OpenGL's diffuse term gives it.
// Rays that escape see the background as a uniform environment radiance.
#pragma once

#include <cstdint>
#include <functional>

#include "gi/raytrace/random.hpp"
#include "gi/raytrace/ray_scene.hpp"
#include "gi/raytrace/whitted.hpp"

namespace candela::gi {

struct PathOptions {
  int samples = 16;        // paths per pixel
  int max_depth = 32;      // vertices per path at most (Russian roulette ends most earlier)
  int roulette_depth = 3;  // Russian roulette from this bounce on
  uint32_t seed = 0;
  int thread_count = 0;             // 0: CANDELA_THREADS or all cores
  std::function<void()> tile_done;  // optional: after each tile (tile_render.hpp), any thread
};

// One path's estimate of the radiance arriving along `ray`.
Vec3 trace_path(const RayScene& scene, const Ray& ray, const PathOptions& options, Random& random,
                TraceCounters& counters);

RenderResult render_path(const RayScene& scene, const PathOptions& options);

}  // namespace candela::gi
