// glTF 2.0 import (mesh_import.hpp import_gltf), read by tinygltf: the
// default scene's node hierarchy with its transforms, triangle primitives
// (POSITION, NORMAL, indices), metallic-roughness materials approximated as
// Phong, and KHR_lights_punctual lights. Every accessor is checked against
// its buffer before it is read, and every index against the vertex count.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/mat.hpp"
#include "core/transform.hpp"
#include "geom/normals.hpp"
#include "scene/mesh_import.hpp"
#include "scene/scene_json.hpp"

namespace candela::scene {
namespace {

constexpr int kModeTriangles = 4;

Mat4 node_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    float m[16];
    for (int i = 0; i < 16; ++i) m[i] = static_cast<float>(node.matrix[static_cast<size_t>(i)]);
    return Mat4::from_column_major(m);
  }
  Mat4 t = Mat4::identity(), r = Mat4::identity(), s = Mat4::identity();
  if (node.translation.size() == 3)
    t = translate({static_cast<float>(node.translation[0]), static_cast<float>(node.translation[1]),
                   static_cast<float>(node.translation[2])});
  if (node.scale.size() == 3)
    s = scale({static_cast<float>(node.scale[0]), static_cast<float>(node.scale[1]),
               static_cast<float>(node.scale[2])});
  if (node.rotation.size() == 4) {  // unit quaternion (x, y, z, w)
    const auto x = static_cast<float>(node.rotation[0]), y = static_cast<float>(node.rotation[1]);
    const auto z = static_cast<float>(node.rotation[2]), w = static_cast<float>(node.rotation[3]);
    r = Mat4::from_columns({1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0},
                           {2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0},
                           {2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0},
                           {0, 0, 0, 1});
  }
  return t * r * s;
}

// Reads accessor `index` as `components` floats per element (FLOAT only),
// or returns an error string.
std::string read_floats(const tinygltf::Model& model, int index, int components,
                        std::vector<float>& out) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return "no such accessor";
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  if (accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
      tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type)) != components)
    return "accessor " + std::to_string(index) + " is not " + std::to_string(components) +
           " floats per element";
  if (accessor.bufferView < 0 ||
      static_cast<size_t>(accessor.bufferView) >= model.bufferViews.size())
    return "accessor " + std::to_string(index) +
           " has no buffer view (sparse accessors are not supported)";
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
    return "bad buffer";
  const auto& data = model.buffers[static_cast<size_t>(view.buffer)].data;
  const size_t element = sizeof(float) * static_cast<size_t>(components);
  const size_t stride = view.byteStride ? view.byteStride : element;
  const size_t start = view.byteOffset + accessor.byteOffset;
  if (accessor.count > 0 &&
      (stride < element ||
       start + stride * (accessor.count - 1) + element > view.byteOffset + view.byteLength ||
       view.byteOffset + view.byteLength > data.size()))
    return "accessor " + std::to_string(index) + " reaches beyond its buffer";
  out.resize(accessor.count * static_cast<size_t>(components));
  for (size_t i = 0; i < accessor.count; ++i)
    std::memcpy(&out[i * static_cast<size_t>(components)], data.data() + start + i * stride,
                element);
  for (float v : out)
    if (!std::isfinite(v) || std::fabs(v) > kMaxCoordinate)
      return "accessor " + std::to_string(index) + " holds a non-finite or absurd value";
  return {};
}

std::string read_indices(const tinygltf::Model& model, int index, std::vector<uint32_t>& out) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) return "no such accessor";
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
  if (accessor.type != TINYGLTF_TYPE_SCALAR || (size != 1 && size != 2 && size != 4) ||
      accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    return "index accessor " + std::to_string(index) + " is not unsigned integers";
  if (accessor.bufferView < 0 ||
      static_cast<size_t>(accessor.bufferView) >= model.bufferViews.size())
    return "index accessor " + std::to_string(index) + " has no buffer view";
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size())
    return "bad buffer";
  const auto& data = model.buffers[static_cast<size_t>(view.buffer)].data;
  const size_t start = view.byteOffset + accessor.byteOffset;
  const size_t stride = view.byteStride ? view.byteStride : static_cast<size_t>(size);
  if (accessor.count > 0 && (start + stride * (accessor.count - 1) + static_cast<size_t>(size) >
                                 view.byteOffset + view.byteLength ||
                             view.byteOffset + view.byteLength > data.size()))
    return "index accessor " + std::to_string(index) + " reaches beyond its buffer";
  out.resize(accessor.count);
  for (size_t i = 0; i < accessor.count; ++i) {
    const unsigned char* p = data.data() + start + i * stride;
    uint32_t value = 0;
    if (size == 1) value = *p;
    if (size == 2) {
      uint16_t v;
      std::memcpy(&v, p, 2);
      value = v;
    }
    if (size == 4) std::memcpy(&value, p, 4);
    out[i] = value;
  }
  return {};
}

// Metallic-roughness as Phong: metals reflect their base colour
// specularly, dielectrics 4 %; the Blinn-Phong exponent that matches a GGX
// lobe of roughness α = roughness² is about 2/α² − 2 (Walter et al. 2007).
Material material_from_gltf(const tinygltf::Material& m) {
  Material material;
  material.name = m.name;
  const auto& pbr = m.pbrMetallicRoughness;
  Vec3 base{1, 1, 1};
  float opacity = 1.0f;
  if (pbr.baseColorFactor.size() == 4) {
    base = {static_cast<float>(pbr.baseColorFactor[0]), static_cast<float>(pbr.baseColorFactor[1]),
            static_cast<float>(pbr.baseColorFactor[2])};
    opacity = std::clamp(static_cast<float>(pbr.baseColorFactor[3]), 0.0f, 1.0f);
  }
  base = min(max(base, Vec3{}), Vec3{1, 1, 1});
  const float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
  const float roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.02f, 1.0f);
  const Vec3 diffuse = base * (1.0f - metallic);
  const Vec3 specular = Vec3{0.04f, 0.04f, 0.04f} * (1.0f - metallic) + base * metallic;
  const float alpha = roughness * roughness;
  material.phong.ambient = {diffuse, 1.0f};
  material.phong.diffuse = {diffuse, opacity};
  material.phong.specular = {specular, 1.0f};
  if (m.emissiveFactor.size() == 3)
    material.phong.emission = {std::max(0.0f, static_cast<float>(m.emissiveFactor[0])),
                               std::max(0.0f, static_cast<float>(m.emissiveFactor[1])),
                               std::max(0.0f, static_cast<float>(m.emissiveFactor[2])), 1.0f};
  material.phong.shininess = std::clamp(2.0f / (alpha * alpha) - 2.0f, 0.0f, 1000.0f);
  material.reflectance = base * metallic * (1.0f - roughness);
  material.reflectivity = diffuse;
  return material;
}

struct GltfReader {
  const tinygltf::Model& model;
  ImportedMesh imported;
  std::vector<long long> part_of_material;  // per glTF material (+1 for none)

  std::string add_primitive(const tinygltf::Primitive& primitive, const Mat4& transform) {
    if (primitive.mode != kModeTriangles && primitive.mode != -1) {
      imported.warnings.push_back("a primitive that is not TRIANGLES is skipped");
      return {};
    }
    auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) return "a primitive without POSITION";
    std::vector<float> positions, normals;
    if (std::string e = read_floats(model, position->second, 3, positions); !e.empty()) return e;
    const size_t vertex_count = positions.size() / 3;
    if (auto normal = primitive.attributes.find("NORMAL"); normal != primitive.attributes.end()) {
      if (std::string e = read_floats(model, normal->second, 3, normals); !e.empty()) return e;
      if (normals.size() != positions.size()) return "NORMAL and POSITION counts differ";
    }
    std::vector<uint32_t> indices;
    if (primitive.indices >= 0) {
      if (std::string e = read_indices(model, primitive.indices, indices); !e.empty()) return e;
    } else {
      for (size_t i = 0; i < vertex_count; ++i) indices.push_back(static_cast<uint32_t>(i));
    }
    for (uint32_t i : indices)
      if (i >= vertex_count)
        return "index " + std::to_string(i) + " is out of range (" + std::to_string(vertex_count) +
               " vertices)";
    geom::Mesh& mesh = part_for(primitive.material).mesh;
    const Mat3 normal_matrix = inverse_transpose(transform);
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
      Vec3 p[3];
      for (int k = 0; k < 3; ++k) {
        const size_t v = indices[t + static_cast<size_t>(k)] * size_t{3};
        p[k] = transform_point(transform, {positions[v], positions[v + 1], positions[v + 2]}).xyz();
      }
      const Vec3 face = geom::triangle_normal_counter_clockwise(p[0], p[1], p[2]);
      const auto base = static_cast<uint32_t>(mesh.positions.size());
      for (int k = 0; k < 3; ++k) {
        const size_t v = indices[t + static_cast<size_t>(k)] * size_t{3};
        mesh.positions.push_back(p[k]);
        mesh.normals.push_back(
            normals.empty()
                ? face
                : geom::normalize_or_zero(normal_matrix *
                                          Vec3{normals[v], normals[v + 1], normals[v + 2]}));
      }
      mesh.triangles.push_back({base, base + 1, base + 2});
    }
    return {};
  }

  ImportedPart& part_for(int material) {
    if (material < -1 || material >= static_cast<int>(model.materials.size())) material = -1;
    long long& part = part_of_material[static_cast<size_t>(material + 1)];
    if (part < 0) {
      part = static_cast<long long>(imported.parts.size());
      ImportedPart p;
      p.material = material >= 0
                       ? material_from_gltf(model.materials[static_cast<size_t>(material)])
                       : default_material();
      p.name = p.material.name;
      imported.parts.push_back(std::move(p));
    }
    return imported.parts[static_cast<size_t>(part)];
  }

  void add_light(const tinygltf::Node& node, const Mat4& transform) {
    auto extension = node.extensions.find("KHR_lights_punctual");
    if (extension == node.extensions.end() || !extension->second.Has("light")) return;
    const int index = extension->second.Get("light").GetNumberAsInt();
    if (index < 0 || static_cast<size_t>(index) >= model.lights.size()) return;
    const tinygltf::Light& gl = model.lights[static_cast<size_t>(index)];
    Light light;
    light.name = gl.name;
    Vec3 color{1, 1, 1};
    if (gl.color.size() == 3)
      color = {static_cast<float>(gl.color[0]), static_cast<float>(gl.color[1]),
               static_cast<float>(gl.color[2])};
    light.diffuse = light.specular =
        max(color, Vec3{}) * std::clamp(static_cast<float>(gl.intensity), 0.0f, 1e6f);
    light.position = transform_point(transform, {}).xyz();
    // glTF lights shine down their local −z.
    const Vec3 forward = geom::normalize_or_zero(transform_vector(transform, {0, 0, -1}));
    if (gl.type == "directional") {
      light.type = LightType::kDirectional;
      light.direction = forward;
    } else {
      light.type = gl.type == "spot" ? LightType::kSpot : LightType::kPoint;
      light.attenuation = {1.0f, 0.0f, 1.0f};  // inverse square, finite at the light
      if (light.type == LightType::kSpot) {
        light.spot_direction = forward;
        light.spot_cutoff =
            std::clamp(static_cast<float>(gl.spot.outerConeAngle) * 180.0f / kPi, 0.0f, 90.0f);
      }
    }
    if (light.type == LightType::kDirectional && forward == Vec3{}) return;
    imported.lights.push_back(light);
  }

  std::string visit(int node_index, const Mat4& parent, int depth) {
    if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size())
      return "bad node index";
    if (depth > 64) return "the node hierarchy is deeper than 64 (a cycle?)";
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(node_index)];
    const Mat4 transform = parent * node_matrix(node);
    if (node.mesh >= 0) {
      if (static_cast<size_t>(node.mesh) >= model.meshes.size()) return "bad mesh index";
      for (const tinygltf::Primitive& primitive :
           model.meshes[static_cast<size_t>(node.mesh)].primitives)
        if (std::string e = add_primitive(primitive, transform); !e.empty())
          return "mesh " + std::to_string(node.mesh) + ": " + e;
    }
    add_light(node, transform);
    for (int child : node.children)
      if (std::string e = visit(child, transform, depth + 1); !e.empty()) return e;
    return {};
  }
};

// Textures are not used: images are accepted and left undecoded.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Result<ImportedMesh> import_gltf(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return Error{path + ": no such file"};
  if (fs::file_size(path, error) > kMaxMeshFileBytes)
    return Error{path + ": larger than " + std::to_string(kMaxMeshFileBytes >> 20) + " MiB"};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string errors, warnings;
  const bool binary = fs::path(path).extension() == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &errors, &warnings, path)
                         : loader.LoadASCIIFromFile(&model, &errors, &warnings, path);
  if (!ok) return Error{path + ": " + (errors.empty() ? "cannot read glTF" : errors)};
  GltfReader reader{model, {}, std::vector<long long>(model.materials.size() + 1, -1)};
  if (!warnings.empty()) reader.imported.warnings.push_back(warnings);
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const size_t scene =
        model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
            ? static_cast<size_t>(model.defaultScene)
            : 0;
    roots = model.scenes[scene].nodes;
  } else {
    for (size_t i = 0; i < model.nodes.size(); ++i) roots.push_back(static_cast<int>(i));
  }
  for (int root : roots)
    if (std::string e = reader.visit(root, Mat4::identity(), 0); !e.empty())
      return Error{path + ": " + e};
  if (reader.imported.parts.empty()) reader.imported.warnings.push_back("no triangles");
  return std::move(reader.imported);
}

}  // namespace candela::scene
