// A scene::Scene as the ray tracers' World (gi/raytrace/world.hpp), in eye
// space as the raster renderer sets OpenGL up: the same view matrix
// (raster_renderer.hpp view_matrix), the same eye-space lights
// (scene_lights.hpp), the same tessellated shapes (scene/tessellate.hpp) —
// except spheres, which stay analytic — so the renderers see one scene.
//
// Consumes: a scene and the output size (0: the camera's).
// Produces: the World, and warnings (e.g. lights beyond GL_MAX_LIGHTS for
//   the Whitted local term).
//
// Instancing: objects that are the same imported mesh (one
// scene::TriangleMesh shared_ptr) share one bottom-level BVH.
#pragma once

#include <string>
#include <vector>

#include "gi/raytrace/world.hpp"
#include "scene/scene.hpp"

namespace candela::render {

gi::World ray_tracing_world(const scene::Scene& scene, Vec2i size,
                            std::vector<std::string>* warnings = nullptr);

}  // namespace candela::render
