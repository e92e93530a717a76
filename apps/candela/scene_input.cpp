#include "scene_input.hpp"

#include <cstdio>

#include "scene/scene_reader.hpp"

namespace candela::cli {

std::optional<scene::Scene> load_scene_reporting(const std::string& path, bool strict) {
  Result<scene::LoadedScene> loaded = scene::read_scene_file(path, scene::ReadOptions{strict});
  if (!loaded) {
    std::fprintf(stderr, "candela: error: %s\n", loaded.error().c_str());
    return std::nullopt;
  }
  for (const std::string& warning : loaded->warnings)
    std::fprintf(stderr, "candela: warning: %s\n", warning.c_str());
  return std::move(loaded->scene);
}

}  // namespace candela::cli
