// Point, spot and directional lights in a radiosity solution. They have no
// area, so no hemicube or form factor reaches them; instead each one shoots
// its light first, straight to every receiving element's centre with a
// shadow ray, and the surfaces' reflection of it then takes part in the
// solve as unshot radiance: the lights are the first shooters of
// progressive refinement. Shooting to the receivers' points by rays is what
// lets ray-cast progressive radiosity take light sources with no area
// (Wallace, Elmquist & Haines 1989).
//
// The light's geometry, attenuation and spot factor are the path tracer's
// (gi/raytrace/delta_light.hpp): intensity π × diffuse, so a white Lambert
// surface facing a light reflects what OpenGL's diffuse term gives.
//
// Consumes: lights as glLight holds them, in world space (position w = 0:
//   directional, coming from that direction), the scene's Accel (null: no
//   shadows), a receiving point with its unit normal.
// Produces: the radiance a surface of reflectivity 1 at the point reflects.
#pragma once

#include <span>

#include "core/vec.hpp"
#include "gi/raytrace/accel.hpp"
#include "shade/light.hpp"

namespace candela::gi::radiosity {

// E / π at the point from one light: diffuse × attenuation × spot × cos θ,
// zero where the light is behind the surface, outside its cone or hidden
// (a shadow ray from the point, lifted `offset` along its normal).
Vec3 delta_light_radiance(const shade::Light& light, const Accel* accel, Vec3 point, Vec3 normal,
                          float offset);

// The sum over lights.
Vec3 delta_lights_radiance(std::span<const shade::Light> lights, const Accel* accel, Vec3 point,
                           Vec3 normal, float offset);

}  // namespace candela::gi::radiosity
