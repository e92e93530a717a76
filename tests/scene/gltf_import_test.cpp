// glTF 2.0 import: node transforms baked in, indices checked, metallic-
// roughness approximated as Phong, KHR_lights_punctual read; bad files are
// Errors naming the file and the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene/mesh_import.hpp"
#include "scene/scene_reader.hpp"

namespace candela::scene {
namespace {

namespace fs = std::filesystem;

// A unit quad (4 positions, 6 uint16 indices in one embedded buffer) drawn
// by two nodes, the second a child of the first: translate (10, 0, 0), then
// scale 2. A point light at (0, 5, 0). INDICES is replaced to break it.
const std::string kQuadGltf = R"({"asset": {"version": "2.0"},
 "extensionsUsed": ["KHR_lights_punctual"],
 "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "color": [1, 0.5, 0.25], "intensity": 2}]}},
 "scene": 0, "scenes": [{"nodes": [0, 2]}],
 "nodes": [{"mesh": 0, "translation": [10, 0, 0], "children": [1]}, {"mesh": 0, "scale": [2, 2, 2]},
           {"translation": [0, 5, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
 "materials": [{"name": "brushed", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.2, 1], "metallicFactor": 1, "roughnessFactor": 0.5}}],
 "buffers": [{"byteLength": 60, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAACAPwAAgD8AAAAAAAAAAAAAgD8AAAAAAAABAAIAAAACAAMA"}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": INDICES, "type": "SCALAR"}]})";

class GltfImport : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("candela_gltf_" + std::to_string(getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string write(const std::string& name, std::string text, const std::string& indices = "6") {
    text.replace(text.find("INDICES"), 7, indices);
    std::ofstream(directory_ / name) << text;
    return (directory_ / name).string();
  }
  fs::path directory_;
};

TEST_F(GltfImport, BakesNodeTransformsAndReadsMaterialAndLight) {
  Result<ImportedMesh> mesh = import_gltf(write("quad.gltf", kQuadGltf));
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  ASSERT_EQ(mesh->parts.size(), 1u);
  const geom::Mesh& quads = mesh->parts[0].mesh;
  ASSERT_EQ(quads.triangles.size(), 4u);
  // The parent quad spans x 10..11, the child (scaled 2 inside it) 10..12.
  float max_x = 0;
  for (Vec3 p : quads.positions) max_x = std::max(max_x, p.x);
  EXPECT_FLOAT_EQ(max_x, 12.0f);
  for (Vec3 n : quads.normals) EXPECT_EQ(n, (Vec3{0, 0, 1})) << "face normals of a CCW quad";
  const Material& m = mesh->parts[0].material;
  EXPECT_EQ(m.name, "brushed");
  EXPECT_EQ(m.phong.diffuse.x, 0.0f) << "a metal has no diffuse colour";
  EXPECT_FLOAT_EQ(m.phong.specular.x, 0.8f);
  EXPECT_FLOAT_EQ(m.phong.shininess, 2.0f / 0.0625f - 2.0f);
  ASSERT_EQ(mesh->lights.size(), 1u);
  EXPECT_EQ(mesh->lights[0].type, LightType::kPoint);
  EXPECT_EQ(mesh->lights[0].position, (Vec3{0, 5, 0}));
  EXPECT_EQ(mesh->lights[0].diffuse, (Vec3{2, 1, 0.5f}));
}

TEST_F(GltfImport, RejectsIndicesBeyondTheBuffer) {
  Result<ImportedMesh> mesh = import_gltf(write("long.gltf", kQuadGltf, "600"));
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().find("long.gltf"), std::string::npos) << mesh.error();
}

TEST_F(GltfImport, MalformedFilesAreErrors) {
  std::ofstream(directory_ / "bad.gltf") << "{ not json";
  Result<ImportedMesh> mesh = import_mesh_file((directory_ / "bad.gltf").string());
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().find("bad.gltf"), std::string::npos) << mesh.error();
}

TEST_F(GltfImport, SceneLightsFromGltfFollowTheObjectTransform) {
  write("quad.gltf", kQuadGltf);
  std::ofstream(directory_ / "scene.json")
      << R"({"objects": [{"type": "mesh", "file": "quad.gltf", "translate": [0, 1, 0]}]})";
  Result<LoadedScene> loaded = read_scene_file((directory_ / "scene.json").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  ASSERT_EQ(loaded->scene.lights.size(), 1u);
  EXPECT_EQ(loaded->scene.lights[0].position, (Vec3{0, 6, 0}));
  EXPECT_EQ(loaded->scene.objects.size(), 1u);
}

}  // namespace
}  // namespace candela::scene
