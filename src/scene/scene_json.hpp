// The typed, checked reading of JSON values that scene_reader.cpp builds on:
// each value is read at a JSON path ("objects[2].radius"), checked for type,
// finiteness and range, and every failure names the path and the reason.
// Members of an object that nobody read are reported as unknown keys
// (a warning, an error under strict reading).
//
// Consumes: parsed nlohmann::json values.
// Produces: floats, ints, vectors and strings, or a SceneJsonError.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace candela::scene {

using Json = nlohmann::json;

// Thrown inside the reader only; read_scene turns it into an Error value
// with the file name in front.
struct SceneJsonError : std::runtime_error {
  SceneJsonError(const std::string& json_path, const std::string& reason)
      : std::runtime_error(json_path.empty() ? reason : json_path + ": " + reason) {}
};

[[noreturn]] void fail_at(const std::string& json_path, const std::string& reason);

// "a string", "an array", … for messages.
std::string json_type_phrase(const Json& value);

// Coordinates beyond this are rejected as absurd: squared in float they overflow.
inline constexpr float kMaxCoordinate = 1e18f;

// Reading context shared by all JsonObject readers of one file.
struct JsonReadContext {
  bool strict = false;
  std::vector<std::string> warnings;
};

float read_number(const Json& value, const std::string& json_path, float min, float max);
Vec3 read_vec3(const Json& value, const std::string& json_path, float min, float max);

// The members of one JSON object, read by key; finish() reports the unread ones.
class JsonObject {
 public:
  JsonObject(JsonReadContext& context, const Json& value, std::string json_path);

  const std::string& path() const { return path_; }
  JsonReadContext& context() { return context_; }
  std::string path_of(const std::string& key) const;
  bool has(const std::string& key) const;
  // The member, marked as read; null when absent.
  const Json* find(const std::string& key);
  const Json& require(const std::string& key);

  float number(const std::string& key, float fallback, float min, float max);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  Vec3 vec3(const std::string& key, Vec3 fallback, float min = -kMaxCoordinate,
            float max = kMaxCoordinate);
  // A linear RGB colour: three finite numbers in [0, max].
  Vec3 color(const std::string& key, Vec3 fallback, float max = 1e6f);

  // Unknown keys: a warning each (JSON path and "unknown key"), or under
  // strict reading an error for the first.
  void finish();

 private:
  JsonReadContext& context_;
  const Json& value_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace candela::scene
