#include "render/scene_lights.hpp"

#include "core/transform.hpp"

namespace candela::render {

shade::Light eye_space_light(const scene::Light& light, const Mat4& view) {
  shade::Light gl;
  gl.ambient = {light.ambient, 1.0f};
  gl.diffuse = {light.diffuse, 1.0f};
  gl.specular = {light.specular, 1.0f};
  if (light.type == scene::LightType::kDirectional)
    gl.position = {transform_vector(view, -light.direction), 0.0f};
  else
    gl.position = transform_point(view, light.position);
  if (light.type == scene::LightType::kSpot) {
    gl.spot_direction = transform_vector(view, light.spot_direction);
    gl.spot_cutoff = light.spot_cutoff;
    gl.spot_exponent = light.spot_exponent;
  }
  gl.constant_attenuation = light.attenuation.x;
  gl.linear_attenuation = light.attenuation.y;
  gl.quadratic_attenuation = light.attenuation.z;
  gl.enabled = true;
  return gl;
}

}  // namespace candela::render
