// OBJ/MTL import: geometry, normals and materials as MTL states them, and
// each kind of bad OBJ an Error naming the file and the line.
#include "scene/mesh_import.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene/scene_reader.hpp"

namespace candela::scene {
namespace {

namespace fs = std::filesystem;

class MeshImport : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("candela_mesh_import_" + std::to_string(getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(directory_ / name) << text;
    return (directory_ / name).string();
  }
  fs::path directory_;
};

constexpr const char* kTwoMaterials = R"(mtllib two.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vn 0 0 1
usemtl red
f 1//1 2//1 3//1
usemtl glass
f 1 3 4
)";
constexpr const char* kMtl = R"(newmtl red
Ka 0.1 0 0
Kd 0.8 0.1 0.1
Ks 0.5 0.5 0.5
Ns 50
newmtl glass
Kd 0.1 0.1 0.1
Ke 0 0 0.5
Ni 1.5
d 0.25
)";

TEST_F(MeshImport, ReadsOnePartPerMaterialWithMtlTerms) {
  write("two.mtl", kMtl);
  Result<ImportedMesh> mesh = import_obj(write("two.obj", kTwoMaterials));
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  ASSERT_EQ(mesh->parts.size(), 2u);
  const ImportedPart& red = mesh->parts[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.mesh.triangles.size(), 1u);
  EXPECT_EQ(red.material.phong.ambient, (Vec4{0.1f, 0, 0, 1}));
  EXPECT_EQ(red.material.phong.diffuse, (Vec4{0.8f, 0.1f, 0.1f, 1}));
  EXPECT_EQ(red.material.phong.specular, (Vec4{0.5f, 0.5f, 0.5f, 1}));
  EXPECT_FLOAT_EQ(red.material.phong.shininess, 50.0f);
  const ImportedPart& glass = mesh->parts[1];
  EXPECT_EQ(glass.material.phong.emission, (Vec4{0, 0, 0.5f, 1}));
  EXPECT_FLOAT_EQ(glass.material.ior, 1.5f);
  EXPECT_FLOAT_EQ(glass.material.phong.diffuse.w, 0.25f);
  EXPECT_FLOAT_EQ(glass.material.transmittance.x, 0.75f);
  // The second face gives no normals: the face normal (+z) is used.
  for (Vec3 n : glass.mesh.normals) EXPECT_EQ(n, (Vec3{0, 0, 1}));
}

TEST_F(MeshImport, QuadsAreTriangulated) {
  Result<ImportedMesh> mesh =
      import_obj(write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  ASSERT_EQ(mesh->parts.size(), 1u);
  EXPECT_EQ(mesh->parts[0].mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh->parts[0].material.name, "default");
}

TEST_F(MeshImport, BadIndicesNameTheLine) {
  struct Case {
    const char* text;
    const char* expected;
  };
  for (const Case& c :
       {Case{"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n", ":4: face vertex index 0"},
        Case{"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n", ":4: face vertex index 4 is out of range"},
        Case{"v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 -4\n", ":4: face vertex index -4"},
        Case{"v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nf 1//2 2//1 3//1\n", ":5: face normal index 2"},
        Case{"v 0 0 0\nv 1 0 0\nf 1 2\n", ":3: a face needs at least 3"},
        Case{"v 0 nan 0\n", ":1: coordinate 'nan'"}, Case{"v 0 1e999 0\n", ":1: coordinate"},
        Case{"v 0 0 0\nf 1 x 1\n", ":2: face index 'x'"}}) {
    Result<ImportedMesh> mesh = import_obj(write("bad.obj", c.text));
    ASSERT_FALSE(mesh.ok()) << c.text;
    EXPECT_NE(mesh.error().find("bad.obj" + std::string(c.expected)), std::string::npos)
        << mesh.error();
  }
}

TEST_F(MeshImport, MissingFilesAndFormats) {
  Result<ImportedMesh> missing = import_mesh_file((directory_ / "none.obj").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.obj: no such file"), std::string::npos) << missing.error();
  Result<ImportedMesh> ply = import_mesh_file(write("a.ply", ""));
  ASSERT_FALSE(ply.ok());
}

TEST_F(MeshImport, SceneMeshObjectsResolveRelativeToTheSceneAndTakeAnOverride) {
  write("two.mtl", kMtl);
  write("two.obj", kTwoMaterials);
  const std::string scene_path = write("scene.json", R"({
    "materials": {"gold": {"diffuse": [0.8, 0.6, 0.2]}},
    "objects": [{"type": "mesh", "file": "two.obj", "translate": [0, 0, -1]},
                {"type": "mesh", "file": "two.obj", "material": "gold"}]})");
  Result<LoadedScene> loaded = read_scene_file(scene_path);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.objects.size(), 4u);
  EXPECT_EQ(scene.materials[scene.objects[0].material].name, "red");
  EXPECT_EQ(scene.materials[scene.objects[1].material].name, "glass");
  EXPECT_EQ(scene.materials[scene.objects[2].material].name, "gold");
  EXPECT_EQ(scene.materials[scene.objects[3].material].name, "gold");
  const std::string bad =
      write("bad_scene.json", R"({"objects": [{"type": "mesh", "file": "x.obj"}]})");
  Result<LoadedScene> failed = read_scene_file(bad);
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().find("objects[0].file"), std::string::npos) << failed.error();
  EXPECT_NE(failed.error().find("x.obj: no such file"), std::string::npos) << failed.error();
}

}  // namespace
}  // namespace candela::scene
