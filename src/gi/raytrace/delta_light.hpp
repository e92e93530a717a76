// A point, spot or directional light (no area: a "delta" light) as glLight
// holds it, seen from a surface point: the direction to it, and the
// irradiance it gives with OpenGL's attenuation and spot factor (spec
// §2.14.1) when its intensity is π × its diffuse colour — the convention
// that makes a white Lambert surface facing the light reflect exactly
// OpenGL's diffuse term. Shared by the path tracer's next-event estimation
// and the radiosity renderer's first shot, so both light a scene alike.
//
// Consumes: the light (position w = 0: directional, coming from that
//   direction; enabled), a point and its unit normal, in one space.
// Produces: DeltaLightSample; no light (irradiance 0) for a light behind the
//   surface, outside its cone, disabled, or non-finite input.
#pragma once

#include "core/vec.hpp"
#include "shade/light.hpp"

namespace candela::gi {

struct DeltaLightSample {
  Vec3 irradiance{};         // incident radiance × cos θ, summed over the light (E)
  Vec3 direction{};          // unit, from the point toward the light
  Vec3 target{};             // the light's position; for a directional light, `direction`
  bool directional = false;  // shadow rays then run to infinity
};

// True when the light reaches the point's front (irradiance > 0, before
// any shadow test).
bool sample_delta_light(const shade::Light& light, Vec3 point, Vec3 normal,
                        DeltaLightSample& sample);

}  // namespace candela::gi
