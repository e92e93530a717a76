#include "gi/raytrace/whitted.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "gi/raytrace/camera.hpp"
#include "gi/raytrace/optics.hpp"
#include "gi/raytrace/tile_render.hpp"
#include "shade/lighting.hpp"

namespace candela::gi {
namespace {

shade::PreparedLighting base_lighting(const World& world) {
  shade::LightingParameters parameters;
  for (size_t i = 0; i < static_cast<size_t>(shade::kMaxLights); ++i) {
    parameters.lights[i] = i < world.lights.size() ? world.lights[i].gl : shade::Light{};
    // Enabled whatever the World says, so prepared light i is world light i.
    parameters.lights[i].enabled = i < world.lights.size();
  }
  parameters.model.ambient = {world.ambient, 1.0f};
  parameters.model.local_viewer = true;
  parameters.model.two_sided = true;
  return shade::prepare_lighting(parameters);
}

// The fraction of `light` visible from the surface (0 or 1 but for area lights).
float light_visibility(const RayScene& scene, const SurfacePoint& surface, const WorldLight& light,
                       const WhittedOptions& options, Random& random, TraceCounters& counters) {
  const auto visible_toward = [&](Vec3 target, bool directional) {
    Ray shadow;
    shadow.direction = directional ? target : target - surface.position;
    shadow.origin = offset_ray_origin(surface, shadow.direction);
    shadow.t_max = directional ? kInfinity : 1.0f - 1e-4f;
    if (!directional) shadow.direction = target - shadow.origin;
    ++counters.rays;
    return !scene.occluded(shadow);
  };
  if (light.kind == LightKind::kDirectional)
    return visible_toward(normalize(light.gl.position.xyz()), true) ? 1.0f : 0.0f;
  if (light.kind != LightKind::kArea)
    return visible_toward(light.gl.position.xyz() / light.gl.position.w, false) ? 1.0f : 0.0f;
  const int side = std::max(1, options.area_light_samples);
  int visible = 0;
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const float u = (static_cast<float>(i) + random.uniform()) / static_cast<float>(side);
      const float v = (static_cast<float>(j) + random.uniform()) / static_cast<float>(side);
      visible += visible_toward(light.corner + light.edge_u * u + light.edge_v * v, false);
    }
  return static_cast<float>(visible) / static_cast<float>(side * side);
}

// The OpenGL lighting at the hit, each light's direct terms scaled by its
// visibility, seen from `viewer` (the ray's origin).
Vec3 local_term(const RayScene& scene, const shade::PreparedLighting& base,
                const SurfacePoint& surface, Vec3 viewer, const WhittedOptions& options,
                Random& random, TraceCounters& counters) {
  shade::PreparedLighting lighting = base;
  lighting.front = lighting.back = surface.material->phong;
  const std::vector<WorldLight>& lights = scene.world().lights;
  for (int i = 0; i < lighting.light_count; ++i) {
    shade::PreparedLight& light = lighting.lights[static_cast<size_t>(i)];
    if (light.positional) light.position = light.position - viewer;
    if (!options.shadows) continue;
    const float visibility =
        light_visibility(scene, surface, lights[static_cast<size_t>(i)], options, random, counters);
    if (visibility < 1.0f) {
      const Vec4 keep_alpha{visibility, visibility, visibility, 1.0f};
      light.diffuse = light.diffuse * keep_alpha;
      light.specular = light.specular * keep_alpha;
    }
  }
  const shade::Face face = surface.front_face ? shade::Face::kFront : shade::Face::kBack;
  // light_face negates the normal for a back face; the shading normal is
  // on the front side.
  const shade::LitColor color =
      shade::light_face(lighting, face, surface.position - viewer, surface.shading_normal);
  return color.primary.xyz() + color.secondary.xyz();
}

Vec3 trace_secondary(const RayScene& scene, const SurfacePoint& surface, Vec3 direction, int depth,
                     const WhittedOptions& options, Random& random, TraceCounters& counters) {
  Ray ray;
  ray.direction = direction;
  ray.origin = offset_ray_origin(surface, direction);
  return trace_whitted(scene, ray, depth, options, random, counters);
}

}  // namespace

Vec3 trace_whitted(const RayScene& scene, const Ray& ray, int depth, const WhittedOptions& options,
                   Random& random, TraceCounters& counters) {
  if (depth > options.max_depth) return {};
  ++counters.rays;
  Hit hit;
  if (!scene.intersect(ray, hit)) return scene.world().background;
  const SurfacePoint surface = scene.surface(ray, hit);
  // Prepared per call: cheap next to the shadow rays, and keeps no state.
  const shade::PreparedLighting base = base_lighting(scene.world());
  // OpenGL's local viewer is the eye at the origin, for orthographic
  // cameras too; a secondary ray's viewer is its origin.
  const Vec3 viewer = depth == 0 ? Vec3{} : ray.origin;
  Vec3 color = local_term(scene, base, surface, viewer, options, random, counters);
  const SurfaceMaterial& material = *surface.material;
  const Vec3 d = normalize(ray.direction);
  // The normal on the side the ray came from.
  const Vec3 n = surface.front_face ? surface.shading_normal : -surface.shading_normal;
  const bool mirror =
      material.reflectance.x > 0 || material.reflectance.y > 0 || material.reflectance.z > 0;
  const bool glass =
      material.transmittance.x > 0 || material.transmittance.y > 0 || material.transmittance.z > 0;
  if (!mirror && !glass) return color;
  const Vec3 reflected = reflect(d, n);
  Vec3 reflected_radiance{};
  float fresnel = 1.0f;
  Vec3 refracted{};
  bool transmits = false;
  if (glass) {
    // Entering through the front face: from air (1) into ior.
    const float eta_i = surface.front_face ? 1.0f : material.ior;
    const float eta_t = surface.front_face ? material.ior : 1.0f;
    transmits = refract(d, n, eta_i / eta_t, refracted);
    fresnel = transmits ? fresnel_dielectric(-dot(d, n), eta_i, eta_t) : 1.0f;  // TIR
  }
  if (mirror || fresnel > 0.0f)
    reflected_radiance =
        trace_secondary(scene, surface, reflected, depth + 1, options, random, counters);
  color += material.reflectance * reflected_radiance;
  if (glass) {
    Vec3 transmitted = reflected_radiance * fresnel;
    if (transmits && fresnel < 1.0f)
      transmitted +=
          trace_secondary(scene, surface, refracted, depth + 1, options, random, counters) *
          (1.0f - fresnel);
    color += material.transmittance * transmitted;
  }
  return color;
}

Vec2 stratified_pixel_sample(int index, int count, Random& random) {
  if (count <= 1) return {0.5f, 0.5f};
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const int cell = index % (grid * grid);
  const int column = cell % grid, row = cell / grid;
  return {(static_cast<float>(column) + random.uniform()) / static_cast<float>(grid),
          (static_cast<float>(row) + random.uniform()) / static_cast<float>(grid)};
}

RenderResult render_primary_samples(const RayScene& scene, int samples, int thread_count,
                                    uint32_t seed, bool drop_non_finite,
                                    const std::function<void()>& tile_done,
                                    const RadianceFunction& radiance) {
  const WorldCamera& camera = scene.world().camera;
  std::atomic<int64_t> rays{0};
  samples = std::max(1, samples);
  TileRenderStats stats;
  RenderResult result;
  result.image = render_tiles(
      camera.size, thread_count, seed,
      [&](int x, int y, Random& random) {
        TraceCounters counters;
        Vec3 sum{};
        for (int s = 0; s < samples; ++s) {
          const Vec2 offset = stratified_pixel_sample(s, samples, random);
          const Ray ray = primary_ray(
              camera, {static_cast<float>(x) + offset.x, static_cast<float>(y) + offset.y});
          const Vec3 value = radiance(ray, random, counters);
          if (!drop_non_finite ||
              (std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z)))
            sum += value;
        }
        rays.fetch_add(counters.rays, std::memory_order_relaxed);
        return sum / static_cast<float>(samples);
      },
      &stats, tile_done);
  result.rays = rays.load();
  result.non_finite_pixels = stats.non_finite_pixels;
  return result;
}

RenderResult render_whitted(const RayScene& scene, const WhittedOptions& options) {
  return render_primary_samples(scene, options.samples, options.thread_count, options.seed,
                                /*drop_non_finite=*/false, options.tile_done,
                                [&](const Ray& ray, Random& random, TraceCounters& counters) {
                                  return trace_whitted(scene, ray, 0, options, random, counters);
                                });
}

}  // namespace candela::gi
