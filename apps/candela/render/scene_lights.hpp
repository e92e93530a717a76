// A scene light as OpenGL state: what glLight would store for it in eye
// space (directional: position (−direction, 0); an area light: a point light
// at its centre with its diffuse and specular). Shared by the raster
// renderer (the pipeline's lights) and the ray tracers (the same lights for
// the same lighting function), so both light a scene identically.
//
// Consumes: a scene::Light in world space and the view matrix.
// Produces: an enabled shade::Light in eye space.
#pragma once

#include "core/mat.hpp"
#include "scene/scene.hpp"
#include "shade/light.hpp"

namespace candela::render {

shade::Light eye_space_light(const scene::Light& light, const Mat4& view);

}  // namespace candela::render
