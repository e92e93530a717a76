// The built-in default scene of `candela render` with no scene file (and of
// `make demo`): the mission at a glance. Spheres by recursive subdivision of
// an icosahedron at levels 0, 1, 2 and 4 (Angel §6.6) in Phong materials
// (metals and plastics), on a floor, lit by OpenGL's three kinds of light: a
// white point light, a cool directional fill and a warm spot light whose
// pool shows on the floor. Written in the scene format itself
// (docs/scene-format.md), so it is also an example of it.
#pragma once

#include <string_view>

#include "scene/scene.hpp"

namespace candela::demo {

// The scene's JSON text.
std::string_view default_scene_json();

scene::Scene default_scene();

}  // namespace candela::demo
