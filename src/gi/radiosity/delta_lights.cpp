#include "gi/radiosity/delta_lights.hpp"

#include <algorithm>
#include <cmath>

namespace candela::gi::radiosity {
namespace {

constexpr float kPi = 3.14159265358979f;

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Vec3 delta_light_radiance(const shade::Light& light, const Accel* accel, Vec3 point, Vec3 normal,
                          float offset) {
  if (!light.enabled || !finite(point) || !finite(normal)) return {};
  const Vec4 p = light.position;
  Vec3 wi, target;
  float factor = 1.0f, distance = 0.0f;
  if (p.w == 0.0f) {
    wi = normalize(p.xyz());
  } else {
    target = p.xyz() / p.w;
    distance = length(target - point);
    if (!(distance > 0.0f) || !std::isfinite(distance)) return {};
    wi = (target - point) / distance;
    const float k = light.constant_attenuation + light.linear_attenuation * distance +
                    light.quadratic_attenuation * distance * distance;
    factor = 1.0f / std::max(k, 1e-30f);
  }
  if (!finite(wi)) return {};
  if (light.spot_cutoff < shade::kNoSpotCutoff) {
    const float cos_angle = -dot(wi, normalize(light.spot_direction));
    if (!(cos_angle >= std::cos(light.spot_cutoff * kPi / 180.0f))) return {};
    if (light.spot_exponent > 0.0f) factor *= std::pow(cos_angle, light.spot_exponent);
  }
  const float cos_i = dot(normal, wi);
  if (!(cos_i > 0.0f)) return {};
  if (accel != nullptr) {
    const Vec3 origin = point + normal * offset;
    const Ray shadow = p.w == 0.0f ? Ray{origin, wi, 0.0f, kInfinity}
                                   : Ray{origin, target - origin, 0.0f, 1.0f - 1e-4f};
    if (accel->occluded(shadow)) return {};
  }
  const Vec3 radiance = light.diffuse.xyz() * (factor * cos_i);
  return finite(radiance) ? max(radiance, Vec3{}) : Vec3{};
}

Vec3 delta_lights_radiance(std::span<const shade::Light> lights, const Accel* accel, Vec3 point,
                           Vec3 normal, float offset) {
  Vec3 sum{};
  for (const shade::Light& light : lights)
    sum += delta_light_radiance(light, accel, point, normal, offset);
  return sum;
}

}  // namespace candela::gi::radiosity
