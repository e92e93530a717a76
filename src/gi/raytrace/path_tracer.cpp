#include "gi/raytrace/path_tracer.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/transform.hpp"
#include "gi/raytrace/camera.hpp"
#include "gi/raytrace/delta_light.hpp"
#include "gi/raytrace/optics.hpp"
#include "gi/raytrace/tile_render.hpp"
#include "shade/lighting.hpp"

namespace candela::gi {
namespace {

constexpr float kInversePi = 1.0f / kPi;

float average(Vec3 c) {
  return (c.x + c.y + c.z) * (1.0f / 3.0f);
}

// The material's lobes, scaled to conserve energy, and the probabilities
// of choosing each when sampling.
struct Lobes {
  Vec3 diffuse, glossy, mirror, glass;
  float exponent = 1.0f;
  float ior = 1.0f;
  float p_diffuse = 0.0f, p_glossy = 0.0f, p_mirror = 0.0f, p_glass = 0.0f;
  bool has_smooth() const { return p_diffuse + p_glossy > 0.0f; }
};

Lobes lobes_of(const SurfaceMaterial& m) {
  const auto clean = [](Vec3 c) { return max(c, Vec3{}); };
  Lobes lobes;
  lobes.diffuse = clean(m.phong.diffuse.xyz());
  lobes.glossy = clean(m.phong.specular.xyz());
  lobes.mirror = clean(m.reflectance);
  lobes.glass = clean(m.transmittance);
  lobes.exponent = std::max(0.0f, m.phong.shininess);
  lobes.ior = m.ior > 0.0f && std::isfinite(m.ior) ? m.ior : 1.0f;
  const Vec3 total = lobes.diffuse + lobes.glossy + lobes.mirror + lobes.glass;
  const float largest = std::max({total.x, total.y, total.z});
  if (largest > 1.0f) {
    const float s = 1.0f / largest;
    lobes.diffuse *= s, lobes.glossy *= s, lobes.mirror *= s, lobes.glass *= s;
  }
  lobes.p_diffuse = average(lobes.diffuse), lobes.p_glossy = average(lobes.glossy);
  lobes.p_mirror = average(lobes.mirror), lobes.p_glass = average(lobes.glass);
  const float sum = lobes.p_diffuse + lobes.p_glossy + lobes.p_mirror + lobes.p_glass;
  if (sum > 0.0f) {
    lobes.p_diffuse /= sum, lobes.p_glossy /= sum, lobes.p_mirror /= sum, lobes.p_glass /= sum;
  }
  return lobes;
}

// An orthonormal basis around unit n (Duff et al., JCGT 6(1), 2017).
void basis(Vec3 n, Vec3& t, Vec3& b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// A direction around `axis` with density ∝ cos^exponent (cosine-weighted for 1).
Vec3 sample_power_cosine(Vec3 axis, float exponent, Random& random) {
  const float u1 = random.uniform(), u2 = random.uniform();
  const float cos_theta = std::pow(1.0f - u1, 1.0f / (exponent + 1.0f));
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - cos_theta * cos_theta));
  const float phi = 2.0f * kPi * u2;
  Vec3 t, b;
  basis(axis, t, b);
  return normalize(t * (sin_theta * std::cos(phi)) + b * (sin_theta * std::sin(phi)) +
                   axis * cos_theta);
}

// The smooth (non-delta) part: f(wo, wi) and the density of choosing wi by
// sampling the smooth lobes (their choice probabilities included). n faces wo.
void smooth_bsdf(const Lobes& lobes, Vec3 n, Vec3 wo, Vec3 wi, Vec3& f, float& pdf) {
  f = {}, pdf = 0.0f;
  const float cos_i = dot(n, wi);
  if (!(cos_i > 0.0f)) return;
  f = lobes.diffuse * kInversePi;
  pdf = lobes.p_diffuse * cos_i * kInversePi;
  if (lobes.p_glossy > 0.0f) {
    const float cos_alpha = std::max(0.0f, dot(reflect(-wo, n), wi));
    const float lobe = std::pow(cos_alpha, lobes.exponent);
    f += lobes.glossy * ((lobes.exponent + 2.0f) * 0.5f * kInversePi * lobe);
    pdf += lobes.p_glossy * (lobes.exponent + 1.0f) * 0.5f * kInversePi * lobe;
  }
}

float power_heuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

// The density (solid angle) of next-event estimation choosing the point
// `p` on `light` from `from`; 0 when its back faces `from`.
float light_pdf(const WorldLight& light, Vec3 from, Vec3 p) {
  const Vec3 normal = cross(light.edge_u, light.edge_v);
  const float area = length(normal);
  const Vec3 to_light = p - from;
  const float distance2 = dot(to_light, to_light);
  const float cos_light = -dot(to_light, normal) / (area * std::sqrt(distance2));
  if (!(cos_light > 0.0f) || !(area > 0.0f)) return 0.0f;
  return distance2 / (area * cos_light);
}

bool shadow_ray_clear(const RayScene& scene, const SurfacePoint& surface, Vec3 target,
                      bool directional, TraceCounters& counters) {
  Ray shadow;
  shadow.direction = directional ? target : target - surface.position;
  shadow.origin = offset_ray_origin(surface, shadow.direction);
  if (!directional) shadow.direction = target - shadow.origin;
  shadow.t_max = directional ? kInfinity : 1.0f - 1e-4f;
  ++counters.rays;
  return !scene.occluded(shadow);
}

// Next-event estimation: one sample on every light, area lights MIS-weighted
// against BSDF sampling.
Vec3 direct_light(const RayScene& scene, const SurfacePoint& surface, const Lobes& lobes, Vec3 n,
                  Vec3 wo, Random& random, TraceCounters& counters) {
  Vec3 sum{};
  for (const WorldLight& light : scene.world().lights) {
    if (light.kind != LightKind::kArea) {
      DeltaLightSample seen;
      if (!sample_delta_light(light.gl, surface.position, n, seen)) continue;
      Vec3 f;
      float pdf = 0.0f;
      smooth_bsdf(lobes, n, wo, seen.direction, f, pdf);
      if (shadow_ray_clear(scene, surface, seen.target, seen.directional, counters))
        sum += f * seen.irradiance;
      continue;
    }
    const Vec3 p = light.corner + light.edge_u * random.uniform() + light.edge_v * random.uniform();
    const float pdf_light = light_pdf(light, surface.position, p);
    if (!(pdf_light > 0.0f) || !std::isfinite(pdf_light)) continue;
    const Vec3 wi = normalize(p - surface.position);
    Vec3 f;
    float pdf_bsdf = 0.0f;
    smooth_bsdf(lobes, n, wo, wi, f, pdf_bsdf);
    if (f.x <= 0 && f.y <= 0 && f.z <= 0) continue;
    if (!shadow_ray_clear(scene, surface, p, false, counters)) continue;
    sum += f * light.emission * (dot(n, wi) / pdf_light * power_heuristic(pdf_light, pdf_bsdf));
  }
  return sum;
}

struct Bounce {
  Vec3 direction;
  Vec3 weight;  // f·cos / pdf
  bool delta = false;
  float pdf = 0.0f;  // smooth bounces: the density, for MIS
};

// Chooses a lobe and a direction; false when the path is absorbed.
bool sample_bounce(const Lobes& lobes, const SurfacePoint& surface, Vec3 n, Vec3 wo, Random& random,
                   Bounce& bounce) {
  const float choice = random.uniform();
  if (choice < lobes.p_diffuse + lobes.p_glossy) {
    bounce.direction = choice < lobes.p_diffuse
                           ? sample_power_cosine(n, 1.0f, random)
                           : sample_power_cosine(reflect(-wo, n), lobes.exponent, random);
    Vec3 f;
    smooth_bsdf(lobes, n, wo, bounce.direction, f, bounce.pdf);
    if (!(bounce.pdf > 0.0f)) return false;
    bounce.weight = f * (dot(n, bounce.direction) / bounce.pdf);
    return true;
  }
  bounce.delta = true;
  if (choice < lobes.p_diffuse + lobes.p_glossy + lobes.p_mirror) {
    bounce.direction = reflect(-wo, n);
    bounce.weight = lobes.mirror / lobes.p_mirror;
    return true;
  }
  if (!(lobes.p_glass > 0.0f)) return false;
  const float eta_i = surface.front_face ? 1.0f : lobes.ior;
  const float eta_t = surface.front_face ? lobes.ior : 1.0f;
  Vec3 refracted;
  const bool transmits = refract(-wo, n, eta_i / eta_t, refracted);
  const float fresnel = transmits ? fresnel_dielectric(dot(wo, n), eta_i, eta_t) : 1.0f;
  // Reflect with probability F, refract otherwise: the weight is the tint.
  bounce.direction = random.uniform() < fresnel ? reflect(-wo, n) : refracted;
  bounce.weight = lobes.glass / lobes.p_glass;
  return true;
}

}  // namespace

Vec3 trace_path(const RayScene& scene, const Ray& camera_ray, const PathOptions& options,
                Random& random, TraceCounters& counters) {
  Vec3 radiance{}, throughput{1.0f, 1.0f, 1.0f};
  Ray ray = camera_ray;
  bool previous_delta = true;  // the camera ray counts as a delta bounce
  float previous_pdf = 0.0f;
  Vec3 previous_position = ray.origin;
  for (int depth = 0; depth < options.max_depth; ++depth) {
    ++counters.rays;
    Hit hit;
    if (!scene.intersect(ray, hit)) {
      radiance += throughput * scene.world().background;
      break;
    }
    const SurfacePoint surface = scene.surface(ray, hit);
    const SurfaceMaterial& material = *surface.material;
    const Vec3 wo = -normalize(ray.direction);
    if (surface.front_face) {
      const Vec3 emission = max(material.phong.emission.xyz(), Vec3{});
      if (emission.x > 0 || emission.y > 0 || emission.z > 0) {
        float weight = 1.0f;
        if (!previous_delta && surface.area_light >= 0) {
          const WorldLight& light = scene.world().lights[static_cast<size_t>(surface.area_light)];
          weight =
              power_heuristic(previous_pdf, light_pdf(light, previous_position, surface.position));
        }
        radiance += throughput * emission * weight;
      }
    }
    const Lobes lobes = lobes_of(material);
    const Vec3 n = surface.front_face ? surface.shading_normal : -surface.shading_normal;
    if (lobes.has_smooth())
      radiance += throughput * direct_light(scene, surface, lobes, n, wo, random, counters);
    Bounce bounce;
    if (!sample_bounce(lobes, surface, n, wo, random, bounce)) break;
    throughput = throughput * bounce.weight;
    if (depth + 1 >= options.roulette_depth) {
      const float survive = std::min(0.95f, std::max({throughput.x, throughput.y, throughput.z}));
      if (!(random.uniform() < survive)) break;
      throughput = throughput / survive;
    }
    previous_delta = bounce.delta;
    previous_pdf = bounce.pdf;
    previous_position = surface.position;
    ray = Ray{offset_ray_origin(surface, bounce.direction), bounce.direction};
  }
  return radiance;
}

RenderResult render_path(const RayScene& scene, const PathOptions& options) {
  return render_primary_samples(scene, options.samples, options.thread_count, options.seed,
                                /*drop_non_finite=*/true, options.tile_done,
                                [&](const Ray& ray, Random& random, TraceCounters& counters) {
                                  return trace_path(scene, ray, options, random, counters);
                                });
}

}  // namespace candela::gi
