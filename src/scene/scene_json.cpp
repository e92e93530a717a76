#include "scene/scene_json.hpp"

#include <cmath>
#include <sstream>

namespace candela::scene {
namespace {

std::string format_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string range_phrase(double min, double max) {
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "[" + string.
  std::string phrase("[");
  phrase.append(format_number(min)).append(", ").append(format_number(max)).append("]");
  return phrase;
}

}  // namespace

void fail_at(const std::string& json_path, const std::string& reason) {
  throw SceneJsonError(json_path, reason);
}

std::string json_type_phrase(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::binary:
      return "binary data";
    case Json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

float read_number(const Json& value, const std::string& json_path, float min, float max) {
  if (!value.is_number()) fail_at(json_path, "expected a number, got " + json_type_phrase(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) fail_at(json_path, "not a finite number");
  if (number < min || number > max)
    fail_at(json_path, format_number(number) + " is out of range " + range_phrase(min, max));
  return static_cast<float>(number);
}

Vec3 read_vec3(const Json& value, const std::string& json_path, float min, float max) {
  if (!value.is_array() || value.size() != 3)
    fail_at(json_path, "expected an array of 3 numbers, got " +
                           (value.is_array() ? "an array of " + std::to_string(value.size())
                                             : json_type_phrase(value)));
  Vec3 v;
  for (int i = 0; i < 3; ++i)
    v[i] = read_number(value[static_cast<size_t>(i)], json_path + "[" + std::to_string(i) + "]",
                       min, max);
  return v;
}

JsonObject::JsonObject(JsonReadContext& context, const Json& value, std::string json_path)
    : context_(context), value_(value), path_(std::move(json_path)) {
  if (!value_.is_object()) fail_at(path_, "expected an object, got " + json_type_phrase(value_));
}

std::string JsonObject::path_of(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonObject::has(const std::string& key) const {
  return value_.contains(key);
}

const Json* JsonObject::find(const std::string& key) {
  auto it = value_.find(key);
  if (it == value_.end()) return nullptr;
  read_.insert(key);
  return &*it;
}

const Json& JsonObject::require(const std::string& key) {
  const Json* member = find(key);
  if (member == nullptr) fail_at(path_of(key), "missing (required)");
  return *member;
}

float JsonObject::number(const std::string& key, float fallback, float min, float max) {
  const Json* member = find(key);
  return member ? read_number(*member, path_of(key), min, max) : fallback;
}

int JsonObject::integer(const std::string& key, int fallback, int min, int max) {
  const Json* member = find(key);
  if (member == nullptr) return fallback;
  if (!member->is_number_integer())
    fail_at(path_of(key), "expected an integer, got " + json_type_phrase(*member));
  const auto value = member->get<int64_t>();
  if (value < min || value > max)
    fail_at(path_of(key), std::to_string(value) + " is out of range " + range_phrase(min, max));
  return static_cast<int>(value);
}

bool JsonObject::boolean(const std::string& key, bool fallback) {
  const Json* member = find(key);
  if (member == nullptr) return fallback;
  if (!member->is_boolean())
    fail_at(path_of(key), "expected true or false, got " + json_type_phrase(*member));
  return member->get<bool>();
}

std::string JsonObject::string(const std::string& key, const std::string& fallback) {
  const Json* member = find(key);
  if (member == nullptr) return fallback;
  if (!member->is_string())
    fail_at(path_of(key), "expected a string, got " + json_type_phrase(*member));
  return member->get<std::string>();
}

Vec3 JsonObject::vec3(const std::string& key, Vec3 fallback, float min, float max) {
  const Json* member = find(key);
  return member ? read_vec3(*member, path_of(key), min, max) : fallback;
}

Vec3 JsonObject::color(const std::string& key, Vec3 fallback, float max) {
  return vec3(key, fallback, 0.0f, max);
}

void JsonObject::finish() {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (read_.count(it.key())) continue;
    if (context_.strict) fail_at(path_of(it.key()), "unknown key");
    context_.warnings.push_back(path_of(it.key()) + ": unknown key (ignored)");
  }
}

}  // namespace candela::scene
