// Loading a scene file for a command: the reader's warnings go to stderr
// ("candela: warning: FILE: PATH: unknown key (ignored)"), an error is
// printed as "candela: error: …" and becomes std::nullopt (exit code 2).
#pragma once

#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace candela::cli {

std::optional<scene::Scene> load_scene_reporting(const std::string& path, bool strict);

}  // namespace candela::cli
