#include "gi/raytrace/delta_light.hpp"

#include <algorithm>
#include <cmath>

#include "core/transform.hpp"
#include "gi/raytrace/ray.hpp"

namespace candela::gi {

bool sample_delta_light(const shade::Light& light, Vec3 point, Vec3 normal,
                        DeltaLightSample& sample) {
  sample = {};
  if (!light.enabled || !is_finite(point) || !is_finite(normal)) return false;
  const Vec4 p = light.position;
  float factor = 1.0f;
  if (p.w == 0.0f) {
    sample.direction = normalize(p.xyz());
    sample.target = sample.direction;
    sample.directional = true;
  } else {
    sample.target = p.xyz() / p.w;
    const Vec3 to_light = sample.target - point;
    const float distance = length(to_light);
    if (!(distance > 0.0f) || !std::isfinite(distance)) return false;
    sample.direction = to_light / distance;
    const float k = light.constant_attenuation + light.linear_attenuation * distance +
                    light.quadratic_attenuation * distance * distance;
    factor = 1.0f / std::max(k, 1e-30f);
  }
  if (!is_finite(sample.direction)) return false;
  if (light.spot_cutoff < shade::kNoSpotCutoff) {
    const float cos_angle = -dot(sample.direction, normalize(light.spot_direction));
    if (!(cos_angle >= std::cos(radians(light.spot_cutoff)))) return false;
    if (light.spot_exponent > 0.0f) factor *= std::pow(cos_angle, light.spot_exponent);
  }
  const float cos_i = dot(normal, sample.direction);
  if (!(cos_i > 0.0f)) return false;
  const Vec3 irradiance = light.diffuse.xyz() * (kPi * factor * cos_i);
  if (!is_finite(irradiance)) return false;
  sample.irradiance = max(irradiance, Vec3{});
  return sample.irradiance.x > 0.0f || sample.irradiance.y > 0.0f || sample.irradiance.z > 0.0f;
}

}  // namespace candela::gi
