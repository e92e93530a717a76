// `candela info SCENE [--strict]`: what a scene holds (camera, lights,
// materials, objects by type), its bounds and triangle count, and what each
// renderer will use of it. Printed on stdout; a bad scene exits 2.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "cli_output.hpp"
#include "commands.hpp"
#include "scene/tessellate.hpp"
#include "scene_input.hpp"
#include "shade/light.hpp"

namespace candela::cli {
namespace {

struct InfoOptions {
  std::string scene;
  bool strict = false;
};

std::string vec(Vec3 v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", v.x, v.y, v.z);
  return text;
}

template <class Map>
std::string counts(const Map& map) {
  std::string text;
  for (const auto& [name, count] : map)
    text += (text.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  return text.empty() ? "none" : text;
}

void print_camera(const scene::Camera& camera) {
  std::printf("camera: %s, eye %s, target %s, up %s",
              camera.projection == scene::Projection::kPerspective ? "perspective" : "orthographic",
              vec(camera.eye).c_str(), vec(camera.target).c_str(), vec(camera.up).c_str());
  if (camera.projection == scene::Projection::kPerspective)
    std::printf(", fov_y %g", camera.fov_y);
  else
    std::printf(", box [%g, %g] x [%g, %g]", camera.left, camera.right, camera.bottom, camera.top);
  std::printf(", size %dx%d\n", camera.size.x, camera.size.y);
}

int run_info(const InfoOptions& options) {
  std::optional<scene::Scene> loaded = load_scene_reporting(options.scene, options.strict);
  if (!loaded) return kExitUsage;
  const scene::Scene& scene = *loaded;
  std::printf("scene: %s\n", scene.source.c_str());
  if (!scene.description.empty()) std::printf("description: %s\n", scene.description.c_str());
  print_camera(scene.camera);
  std::printf("background: %s, ambient: %s\n", vec(scene.background).c_str(),
              vec(scene.ambient).c_str());
  std::map<std::string, int> lights, objects;
  size_t area_lights = 0, emissive_objects = 0;
  for (const scene::Light& light : scene.lights) {
    ++lights[scene::light_type_name(light.type)];
    area_lights += light.type == scene::LightType::kArea;
  }
  for (const scene::Object& object : scene.objects) {
    ++objects[scene::shape_type_name(object.shape)];
    const Vec4 e = scene.materials[object.material].phong.emission;
    emissive_objects += e.x > 0 || e.y > 0 || e.z > 0;
  }
  std::printf("lights: %zu (%s)\n", scene.lights.size(), counts(lights).c_str());
  std::printf("materials: %zu\n", scene.materials.size());
  std::printf("objects: %zu (%s), %zu emissive\n", scene.objects.size(), counts(objects).c_str(),
              emissive_objects);
  const scene::SceneGeometryStats stats = scene::geometry_stats(scene);
  if (!stats.bounds.empty())
    std::printf("bounds: %s to %s\n", vec(stats.bounds.min).c_str(), vec(stats.bounds.max).c_str());
  const size_t used = std::min(scene.lights.size(), static_cast<size_t>(shade::kMaxLights));
  std::printf("renderers:\n");
  std::printf("  raster: %zu triangles, %zu of %zu lights%s\n", stats.triangles, used,
              scene.lights.size(),
              area_lights ? " (area lights as point lights at their centres)" : "");
  size_t spheres = 0;
  for (const scene::Object& object : scene.objects)
    spheres += std::holds_alternative<scene::Sphere>(object.shape);
  std::printf(
      "  raytrace: %zu analytic spheres + the other shapes' triangles in a BVH, %zu of %zu "
      "lights%s, shadows, reflection, refraction\n",
      spheres, used, scene.lights.size(),
      area_lights ? " (area lights: soft shadows, lit as at their centres)" : "");
  std::printf(
      "  pathtrace: the same geometry; %zu area lights sampled directly, %zu emissive "
      "objects\n",
      area_lights, emissive_objects);
  std::printf(
      "  radiosity: %zu emissive objects emit, %zu point/spot/directional lights shoot first; "
      "one-sided patches (the front faces receive)\n",
      emissive_objects, scene.lights.size() - area_lights);
  return kExitSuccess;
}

}  // namespace

RunCommand add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* info = app.add_subcommand("info", "describe a scene file and what each renderer uses");
  info->add_option("SCENE", options->scene, "scene file (JSON)")->required();
  info->add_flag("--strict", options->strict, "unknown keys are errors, not warnings");
  return [options] { return run_info(*options); };
}

}  // namespace candela::cli
