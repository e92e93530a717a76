#include "demo/default_scene.hpp"

#include <stdexcept>

#include "scene/scene_reader.hpp"

namespace candela::demo {

std::string_view default_scene_json() {
  return R"({
  "description": "Candela's default scene: spheres by recursive subdivision (levels 0, 1, 2, 4) in Phong materials, lit by a point, a directional and a spot light, on a floor.",
  "camera": {"eye": [0, 2.4, 8.5], "target": [0, 0.9, 0], "up": [0, 1, 0], "fov_y": 38, "size": [960, 600]},
  "background": [0.06, 0.07, 0.1],
  "ambient": [0.12, 0.12, 0.12],
  "materials": {
    "red plastic": {"diffuse": [0.72, 0.1, 0.08], "specular": [0.6, 0.6, 0.6], "shininess": 10},
    "gold": {"ambient": [0.25, 0.2, 0.07], "diffuse": [0.75, 0.61, 0.23], "specular": [0.63, 0.56, 0.37], "shininess": 100},
    "blue plastic": {"diffuse": [0.12, 0.25, 0.75], "specular": [0.6, 0.6, 0.6], "shininess": 40},
    "chrome": {"ambient": [0.25, 0.25, 0.25], "diffuse": [0.4, 0.4, 0.4], "specular": [0.77, 0.77, 0.77], "shininess": 160},
    "floor": {"diffuse": [0.55, 0.55, 0.5], "specular": [0.15, 0.15, 0.15], "shininess": 12}
  },
  "lights": [
    {"type": "point", "name": "key", "position": [4, 6, 6], "diffuse": [0.85, 0.85, 0.85], "specular": [1, 1, 1]},
    {"type": "directional", "name": "fill", "direction": [1, -0.6, -0.8], "diffuse": [0.12, 0.16, 0.3], "specular": [0.1, 0.1, 0.2]},
    {"type": "spot", "name": "spot", "position": [-4, 6, 3], "spot_direction": [3.2, -6, -3], "spot_cutoff": 22, "spot_exponent": 12,
     "diffuse": [0.7, 0.5, 0.25], "specular": [0.6, 0.45, 0.3]}
  ],
  "objects": [
    {"type": "sphere", "name": "level 0", "center": [-3.3, 0.75, 0], "radius": 0.75, "subdivision": 0, "material": "red plastic"},
    {"type": "sphere", "name": "level 1", "center": [-1.1, 0.75, 0], "radius": 0.75, "subdivision": 1, "material": "gold"},
    {"type": "sphere", "name": "level 2", "center": [1.1, 0.75, 0], "radius": 0.75, "subdivision": 2, "material": "blue plastic"},
    {"type": "sphere", "name": "level 4", "center": [3.3, 0.75, 0], "radius": 0.75, "subdivision": 4, "material": "chrome"},
    {"type": "plane", "name": "floor", "point": [0, 0, 0], "normal": [0, 1, 0], "size": 30, "segments": 48, "material": "floor"}
  ]
})";
}

scene::Scene default_scene() {
  Result<scene::LoadedScene> loaded =
      scene::parse_scene(default_scene_json(), "built-in default scene", ".", {true});
  // The text is ours: a failure is a bug, reported as an internal error.
  if (!loaded) throw std::logic_error(loaded.error());
  return std::move(loaded->scene);
}

}  // namespace candela::demo
