#include "scene/mesh_import.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "geom/normals.hpp"
#include "scene/scene_json.hpp"

namespace candela::scene {
namespace {

std::string_view next_token(std::string_view& line) {
  const size_t begin = line.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) {
    line = {};
    return {};
  }
  const size_t end = std::min(line.find_first_of(" \t\r", begin), line.size());
  std::string_view token = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return token;
}

// One "v/vt/vn" corner of a face: each present index must be non-zero and
// refer to an element defined before this line (negative: relative).
std::string check_corner(std::string_view corner, const long long counts[3]) {
  static const char* const kNames[3] = {"vertex", "texture coordinate", "normal"};
  for (int part = 0; part < 3 && !corner.empty(); ++part) {
    const size_t slash = corner.find('/');
    std::string_view index_text = corner.substr(0, slash);
    corner = slash == std::string_view::npos ? std::string_view{} : corner.substr(slash + 1);
    if (index_text.empty()) continue;  // "1//3"
    long long index = 0;
    auto [end, error] =
        std::from_chars(index_text.data(), index_text.data() + index_text.size(), index);
    if (error != std::errc{} || end != index_text.data() + index_text.size())
      return "face index '" + std::string(index_text) + "' is not an integer";
    if (index == 0) return std::string("face ") + kNames[part] + " index 0 (OBJ counts from 1)";
    if (index > counts[part] || -index > counts[part])
      return std::string("face ") + kNames[part] + " index " + std::to_string(index) +
             " is out of range (" + std::to_string(counts[part]) + " defined so far)";
  }
  return {};
}

std::string check_coordinates(std::string_view rest) {
  for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
    const double value = std::strtod(std::string(token).c_str(), nullptr);
    if (!std::isfinite(value) || std::fabs(value) > kMaxCoordinate)
      return "coordinate '" + std::string(token) + "' is not a finite number of sensible size";
  }
  return {};
}

Material material_from_mtl(const tinyobj::material_t& mtl) {
  Material material;
  material.name = mtl.name;
  auto color = [](const tinyobj::real_t* c) {
    return Vec3{std::max(0.0f, c[0]), std::max(0.0f, c[1]), std::max(0.0f, c[2])};
  };
  const float opacity = std::clamp(static_cast<float>(mtl.dissolve), 0.0f, 1.0f);
  material.phong.ambient = {color(mtl.ambient), 1.0f};
  material.phong.diffuse = {color(mtl.diffuse), opacity};
  material.phong.specular = {color(mtl.specular), 1.0f};
  material.phong.emission = {color(mtl.emission), 1.0f};
  material.phong.shininess = std::clamp(static_cast<float>(mtl.shininess), 0.0f, 1000.0f);
  material.ior = std::clamp(static_cast<float>(mtl.ior), 0.1f, 10.0f);
  material.transmittance = Vec3{1.0f, 1.0f, 1.0f} * (1.0f - opacity);
  material.reflectivity = min(color(mtl.diffuse), Vec3{1.0f, 1.0f, 1.0f});
  return material;
}

Vec3 attribute3(const std::vector<tinyobj::real_t>& values, int index) {
  const auto i = static_cast<size_t>(index) * 3;
  return {values[i], values[i + 1], values[i + 2]};
}

// Appends one triangle (unwelded) to `mesh`.
void add_triangle(const tinyobj::attrib_t& attrib, const tinyobj::index_t* corners,
                  geom::Mesh& mesh) {
  Vec3 p[3];
  for (int k = 0; k < 3; ++k) p[k] = attribute3(attrib.vertices, corners[k].vertex_index);
  const Vec3 face_normal = geom::triangle_normal_counter_clockwise(p[0], p[1], p[2]);
  const auto base = static_cast<uint32_t>(mesh.positions.size());
  for (int k = 0; k < 3; ++k) {
    mesh.positions.push_back(p[k]);
    const int n = corners[k].normal_index;
    mesh.normals.push_back(n >= 0 ? geom::normalize_or_zero(attribute3(attrib.normals, n))
                                  : face_normal);
  }
  mesh.triangles.push_back({base, base + 1, base + 2});
}

}  // namespace

Status validate_obj_text(const std::string& text, const std::string& source) {
  long long counts[3] = {0, 0, 0};  // v, vt, vn
  std::istringstream lines(text);
  int line_number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++line_number;
    std::string_view rest(line);
    const std::string_view keyword = next_token(rest);
    std::string problem;
    if (keyword == "v") {
      ++counts[0];
      problem = check_coordinates(rest);
    } else if (keyword == "vt") {
      ++counts[1];
    } else if (keyword == "vn") {
      ++counts[2];
      problem = check_coordinates(rest);
    } else if (keyword == "f") {
      int corners = 0;
      for (std::string_view corner = next_token(rest); !corner.empty() && problem.empty();
           corner = next_token(rest), ++corners)
        problem = check_corner(corner, counts);
      if (problem.empty() && corners < 3)
        problem = "a face needs at least 3 vertices, this one has " + std::to_string(corners);
    }
    if (!problem.empty()) return Error{source + ":" + std::to_string(line_number) + ": " + problem};
  }
  return {};
}

Result<ImportedMesh> import_obj(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return Error{path + ": no such file"};
  if (fs::file_size(path, error) > kMaxMeshFileBytes)
    return Error{path + ": larger than " + std::to_string(kMaxMeshFileBytes >> 20) + " MiB"};
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Error{path + ": cannot read"};
  if (Status valid = validate_obj_text(text.str(), path); !valid) return Error{valid.error()};

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    return Error{path + ": " + (reader.Error().empty() ? "cannot parse OBJ" : reader.Error())};
  ImportedMesh imported;
  std::istringstream warnings(reader.Warning());
  for (std::string line; std::getline(warnings, line);)
    if (!line.empty()) imported.warnings.push_back(line);

  const auto& materials = reader.GetMaterials();
  std::map<int, size_t> part_of_material;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& mesh = shape.mesh;
    size_t offset = 0;
    for (size_t face = 0; face < mesh.num_face_vertices.size(); ++face) {
      const size_t count = mesh.num_face_vertices[face];
      int material_id = face < mesh.material_ids.size() ? mesh.material_ids[face] : -1;
      if (material_id >= static_cast<int>(materials.size())) material_id = -1;
      auto [it, inserted] = part_of_material.try_emplace(material_id, imported.parts.size());
      if (inserted) {
        ImportedPart part;
        part.material = material_id >= 0
                            ? material_from_mtl(materials[static_cast<size_t>(material_id)])
                            : default_material();
        part.name = part.material.name;
        imported.parts.push_back(std::move(part));
      }
      if (count == 3)
        add_triangle(reader.GetAttrib(), &mesh.indices[offset], imported.parts[it->second].mesh);
      offset += count;
    }
  }
  if (imported.parts.empty()) imported.warnings.push_back("no faces");
  return imported;
}

Result<ImportedMesh> import_mesh_file(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".obj") return import_obj(path);
  if (extension == ".gltf" || extension == ".glb") return import_gltf(path);
  return Error{path + ": unknown mesh format '" + extension + "' (expected .obj, .gltf or .glb)"};
}

}  // namespace candela::scene
