#include "gi/radiosity/delta_lights.hpp"

#include "core/transform.hpp"
#include "gi/raytrace/delta_light.hpp"

namespace candela::gi::radiosity {

Vec3 delta_light_radiance(const shade::Light& light, const Accel* accel, Vec3 point, Vec3 normal,
                          float offset) {
  DeltaLightSample seen;
  if (!sample_delta_light(light, point, normal, seen)) return {};
  if (accel != nullptr) {
    const Vec3 origin = point + normal * offset;
    const Ray shadow = seen.directional ? Ray{origin, seen.direction, 0.0f, kInfinity}
                                        : Ray{origin, seen.target - origin, 0.0f, 1.0f - 1e-4f};
    if (accel->occluded(shadow)) return {};
  }
  return seen.irradiance / kPi;  // what a white Lambert surface reflects: E / π
}

Vec3 delta_lights_radiance(std::span<const shade::Light> lights, const Accel* accel, Vec3 point,
                           Vec3 normal, float offset) {
  Vec3 sum{};
  for (const shade::Light& light : lights)
    sum += delta_light_radiance(light, accel, point, normal, offset);
  return sum;
}

}  // namespace candela::gi::radiosity
