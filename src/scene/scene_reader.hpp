// Reads a scene file (JSON, docs/scene-format.md) into a scene::Scene.
//
// Consumes: the file's bytes (or text) and the reading options.
// Produces: the Scene and the warnings (unknown keys), or one Error whose
//   message names the file, the JSON path (objects[2].radius) or the line
//   and column of malformed JSON, and the reason.
//
// What is rejected: malformed JSON, wrong types, NaN / Inf / overflowing
// numbers, values out of range (negative radii, colours below 0,
// coordinates beyond 1e18), absurd image sizes (a side outside
// 1..kMaxImageSide or more than kMaxImagePixels pixels), unknown materials,
// singular transforms, unknown keys under `strict`, files larger than
// kMaxSceneFileBytes, meshes that fail to import (scene/obj_import.hpp).
// Memory stays bounded by those limits.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"
#include "scene/scene.hpp"

namespace candela::scene {

inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 1LL << 26;  // 8192 × 8192
inline constexpr size_t kMaxSceneFileBytes = 64u << 20;
inline constexpr size_t kMaxSceneLights = 1024;
inline constexpr size_t kMaxSceneObjects = 100000;

struct ReadOptions {
  bool strict = false;  // unknown keys are errors, not warnings
};

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // each "FILE: PATH: reason"
};

Result<LoadedScene> read_scene_file(const std::string& path, const ReadOptions& options = {});

// `source_name` names the text in messages; relative mesh files are found
// in `base_directory`.
Result<LoadedScene> parse_scene(std::string_view text, const std::string& source_name,
                                const std::string& base_directory, const ReadOptions& options = {});

}  // namespace candela::scene
