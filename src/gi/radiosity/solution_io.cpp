#include "gi/radiosity/solution_io.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/file_io.hpp"

namespace candela::gi::radiosity {
namespace {

using Json = nlohmann::json;

Error error_in(const std::string& source, const std::string& what) {
  return Error{source + ": " + what};
}

// The array `key` of numbers, a multiple of 3 long, all finite.
Result<std::vector<double>> triples(const Json& json, const char* key, const std::string& source) {
  const auto found = json.find(key);
  if (found == json.end() || !found->is_array())
    return error_in(source, std::string("\"") + key + "\" is missing or not an array");
  if (found->size() % 3 != 0)
    return error_in(source, std::string("\"") + key + "\" does not hold triples (length " +
                                std::to_string(found->size()) + ")");
  std::vector<double> values;
  values.reserve(found->size());
  for (size_t i = 0; i < found->size(); ++i) {
    const Json& v = (*found)[i];
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      return error_in(
          source, std::string("\"") + key + "\"[" + std::to_string(i) + "] is not a finite number");
    values.push_back(v.get<double>());
  }
  return values;
}

}  // namespace

std::string solution_to_json(const DisplayMesh& mesh, const std::string& info_json) {
  Json json;
  json["format"] = kSolutionFormat;
  json["version"] = kSolutionVersion;
  std::vector<float> positions, radiance;
  std::vector<uint32_t> triangles;
  for (const Vec3& p : mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
  for (const Vec3& r : mesh.radiance) radiance.insert(radiance.end(), {r.x, r.y, r.z});
  for (const geom::Triangle& t : mesh.triangles)
    triangles.insert(triangles.end(), t.begin(), t.end());
  json["positions"] = positions;
  json["radiance"] = radiance;
  json["triangles"] = triangles;
  if (!info_json.empty()) {
    Json info = Json::parse(info_json, nullptr, false);
    if (!info.is_discarded()) json["info"] = std::move(info);
  }
  return json.dump();
}

Result<DisplayMesh> solution_from_json(const std::string& text, const std::string& source) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return error_in(source, "not a JSON object");
  if (json.value("format", std::string{}) != kSolutionFormat)
    return error_in(source, std::string("\"format\" is not \"") + kSolutionFormat + "\"");
  if (!json.contains("version") || !json["version"].is_number_integer() ||
      json["version"].get<int>() != kSolutionVersion)
    return error_in(source, "unsupported \"version\" (this build reads version " +
                                std::to_string(kSolutionVersion) + ")");
  Result<std::vector<double>> positions_read = triples(json, "positions", source);
  if (!positions_read) return Error{positions_read.error()};
  Result<std::vector<double>> radiance_read = triples(json, "radiance", source);
  if (!radiance_read) return Error{radiance_read.error()};
  Result<std::vector<double>> triangles_read = triples(json, "triangles", source);
  if (!triangles_read) return Error{triangles_read.error()};
  const std::vector<double>* positions = &positions_read.value();
  const std::vector<double>* radiance = &radiance_read.value();
  const std::vector<double>* triangles = &triangles_read.value();
  if (radiance->size() != positions->size())
    return error_in(source, "\"radiance\" and \"positions\" differ in length");
  DisplayMesh mesh;
  const size_t vertex_count = positions->size() / 3;
  for (size_t i = 0; i < positions->size(); i += 3) {
    const Vec3 p{static_cast<float>((*positions)[i]), static_cast<float>((*positions)[i + 1]),
                 static_cast<float>((*positions)[i + 2])};
    const Vec3 r{static_cast<float>((*radiance)[i]), static_cast<float>((*radiance)[i + 1]),
                 static_cast<float>((*radiance)[i + 2])};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return error_in(source, "position " + std::to_string(i / 3) + " is beyond float range");
    if (!(r.x >= 0 && r.y >= 0 && r.z >= 0) || !std::isfinite(r.x + r.y + r.z))
      return error_in(source, "radiance " + std::to_string(i / 3) + " is negative or too large");
    mesh.positions.push_back(p);
    mesh.radiance.push_back(r);
  }
  for (size_t i = 0; i < triangles->size(); i += 3) {
    geom::Triangle t{};
    for (int k = 0; k < 3; ++k) {
      const double index = (*triangles)[i + static_cast<size_t>(k)];
      if (index < 0 || index >= static_cast<double>(vertex_count) || index != std::floor(index))
        return error_in(source, "\"triangles\"[" + std::to_string(i + static_cast<size_t>(k)) +
                                    "] is not a vertex index below " +
                                    std::to_string(vertex_count));
      t[static_cast<size_t>(k)] = static_cast<uint32_t>(index);
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

Status save_solution(const std::string& path, const DisplayMesh& mesh,
                     const std::string& info_json) {
  const std::string text = solution_to_json(mesh, info_json);
  return write_file_atomically(path,
                               {reinterpret_cast<const unsigned char*>(text.data()), text.size()});
}

Result<DisplayMesh> load_solution(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot be read"};
  std::stringstream buffer;
  buffer << in.rdbuf();
  return solution_from_json(buffer.str(), path);
}

}  // namespace candela::gi::radiosity
