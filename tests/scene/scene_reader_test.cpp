// The scene reader: every field lands where docs/scene-format.md says, and
// every kind of bad input is an Error naming the file, the JSON path (or the
// line) and the reason.
#include "scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/transform.hpp"

namespace candela::scene {
namespace {

Result<LoadedScene> parse(const std::string& text, bool strict = false) {
  return parse_scene(text, "test.json", ".", ReadOptions{strict});
}

// The error of parsing `text`, which must fail.
std::string error_of(const std::string& text, bool strict = false) {
  Result<LoadedScene> loaded = parse(text, strict);
  EXPECT_FALSE(loaded.ok()) << text;
  return loaded.ok() ? std::string() : loaded.error();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SceneReader, EmptyObjectGivesTheDefaults) {
  Result<LoadedScene> loaded = parse("{}");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const Scene& scene = loaded->scene;
  EXPECT_EQ(scene.camera.size, (Vec2i{512, 512}));
  EXPECT_EQ(scene.ambient, (Vec3{0.2f, 0.2f, 0.2f}));
  EXPECT_TRUE(scene.objects.empty());
  EXPECT_TRUE(loaded->warnings.empty());
}

TEST(SceneReader, ReadsCameraLightsMaterialsAndObjects) {
  Result<LoadedScene> loaded = parse(R"({
    "description": "a test",
    "camera": {"eye": [0, 1, 6], "target": [0, 1, 0], "up": [0, 1, 0], "fov_y": 40,
               "size": [320, 200], "near": 0.5, "far": 50},
    "background": [0.1, 0.2, 0.3], "ambient": [0, 0, 0],
    "materials": {"red": {"diffuse": [0.8, 0.1, 0.1], "specular": [1, 1, 1], "shininess": 60}},
    "lights": [
      {"type": "point", "position": [1, 2, 3], "attenuation": [1, 0.1, 0]},
      {"type": "directional", "direction": [0, -1, 0], "diffuse": [0.5, 0.5, 0.5]},
      {"type": "spot", "position": [0, 4, 0], "spot_direction": [0, -1, 0], "spot_cutoff": 20,
       "spot_exponent": 8}],
    "objects": [
      {"type": "sphere", "center": [0, 1, 0], "radius": 0.5, "material": "red", "subdivision": 2},
      {"type": "box", "min": [-1, 0, -1], "max": [1, 0.1, 1], "material": {"diffuse": [0, 1, 0]}},
      {"type": "quad", "corner": [0, 0, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, -1]}]})");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const Scene& scene = loaded->scene;
  EXPECT_EQ(scene.description, "a test");
  EXPECT_EQ(scene.camera.eye, (Vec3{0, 1, 6}));
  EXPECT_FLOAT_EQ(scene.camera.fov_y, 40.0f);
  EXPECT_EQ(scene.camera.size, (Vec2i{320, 200}));
  EXPECT_FLOAT_EQ(scene.camera.far, 50.0f);
  EXPECT_EQ(scene.background, (Vec3{0.1f, 0.2f, 0.3f}));
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].type, LightType::kPoint);
  EXPECT_EQ(scene.lights[0].attenuation, (Vec3{1, 0.1f, 0}));
  EXPECT_EQ(scene.lights[1].type, LightType::kDirectional);
  EXPECT_EQ(scene.lights[1].diffuse, (Vec3{0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(scene.lights[2].type, LightType::kSpot);
  EXPECT_FLOAT_EQ(scene.lights[2].spot_cutoff, 20.0f);
  ASSERT_EQ(scene.objects.size(), 3u);
  const Material& red = scene.materials[scene.objects[0].material];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.phong.diffuse, (Vec4{0.8f, 0.1f, 0.1f, 1}));
  EXPECT_EQ(red.phong.ambient, (Vec4{0.8f, 0.1f, 0.1f, 1})) << "ambient follows diffuse";
  EXPECT_FLOAT_EQ(red.phong.shininess, 60.0f);
  EXPECT_EQ(std::get<Sphere>(scene.objects[0].shape).subdivision, 2);
  EXPECT_EQ(scene.materials[scene.objects[1].material].phong.diffuse, (Vec4{0, 1, 0, 1}));
  EXPECT_EQ(scene.materials[scene.objects[2].material].name, "default");
  EXPECT_TRUE(loaded->warnings.empty());
}

TEST(SceneReader, TransformIsTranslateRotateScaleInThatOrder) {
  Result<LoadedScene> loaded = parse(R"({"objects": [{"type": "sphere",
      "translate": [1, 2, 3], "rotate": {"axis": [0, 0, 1], "angle": 90}, "scale": 2}]})");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const Mat4& m = loaded->scene.objects[0].transform;
  // (1, 0, 0): scaled to (2, 0, 0), rotated to (0, 2, 0), moved to (1, 4, 3).
  const Vec4 p = m * Vec4{1, 0, 0, 1};
  EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  EXPECT_NEAR(p.y, 4.0f, 1e-5f);
  EXPECT_NEAR(p.z, 3.0f, 1e-5f);
}

TEST(SceneReader, MatrixIsRowMajorAndExclusive) {
  Result<LoadedScene> loaded = parse(R"({"objects": [{"type": "sphere",
      "matrix": [[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]]}]})");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(loaded->scene.objects[0].transform * Vec4(0, 0, 0, 1), (Vec4{5, 6, 7, 1}));
  EXPECT_TRUE(contains(error_of(R"({"objects": [{"type": "sphere", "translate": [1, 0, 0],
      "matrix": [[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7], [0, 0, 0, 1]]}]})"),
                       "objects[0].matrix: cannot be combined"));
}

TEST(SceneReader, AreaLightIsAnEmissiveQuadAndALightAtItsCentre) {
  Result<LoadedScene> loaded = parse(R"({"lights": [{"type": "area", "corner": [0, 2, 0],
      "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "emission": [5, 5, 5]}]})");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const Scene& scene = loaded->scene;
  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].position, (Vec3{0.5f, 2, 0.5f}));
  EXPECT_EQ(scene.lights[0].diffuse, (Vec3{5, 5, 5}));
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Quad>(scene.objects[0].shape));
  EXPECT_EQ(scene.materials[scene.objects[0].material].phong.emission, (Vec4{5, 5, 5, 1}));
}

TEST(SceneReader, MalformedJsonNamesTheFileAndLine) {
  const std::string error = error_of("{\n  \"camera\": {\n    \"eye\": [0, 0, \n}");
  EXPECT_TRUE(contains(error, "test.json")) << error;
  EXPECT_TRUE(contains(error, "malformed JSON")) << error;
  EXPECT_TRUE(contains(error, "line 4")) << error;
}

TEST(SceneReader, NonFiniteAndOverflowingNumbersAreRejected) {
  EXPECT_TRUE(contains(error_of(R"({"ambient": [NaN, 0, 0]})"), "malformed JSON"));
  EXPECT_TRUE(contains(error_of(R"({"ambient": [Infinity, 0, 0]})"), "malformed JSON"));
  const std::string overflow = error_of(R"({"camera": {"eye": [1e999, 0, 0]}})");
  EXPECT_TRUE(contains(overflow, "overflow")) << overflow;
  const std::string huge = error_of(R"({"camera": {"eye": [1e30, 0, 0]}})");
  EXPECT_TRUE(contains(huge, "camera.eye[0]")) << huge;
  EXPECT_TRUE(contains(huge, "out of range")) << huge;
}

TEST(SceneReader, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = "{\"description\": " + std::string(100000, '[') + "}";
  const std::string error = error_of(deep);
  EXPECT_TRUE(contains(error, "test.json: arrays and objects nest deeper than 64")) << error;
  // Brackets inside strings do not count.
  Result<LoadedScene> loaded = parse(
      R"({"description": "[[[[[[[[[[\"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["})");
  EXPECT_TRUE(loaded.ok()) << loaded.error();
}

TEST(SceneReader, WrongTypesNameThePath) {
  std::string error = error_of(R"({"objects": [{"type": "sphere", "radius": "big"}]})");
  EXPECT_TRUE(contains(error, "test.json: objects[0].radius: expected a number, got a string"))
      << error;
  error = error_of(R"({"camera": {"eye": [0, 1]}})");
  EXPECT_TRUE(contains(error, "camera.eye: expected an array of 3 numbers")) << error;
  error = error_of(R"({"lights": {"type": "point"}})");
  EXPECT_TRUE(contains(error, "lights: expected an array")) << error;
  error = error_of(R"([1, 2])");
  EXPECT_TRUE(contains(error, "expected an object")) << error;
}

TEST(SceneReader, UnknownKeysWarnOrFailUnderStrict) {
  const std::string text = R"({"objects": [{"type": "sphere", "radus": 2}], "extra": 1})";
  Result<LoadedScene> loaded = parse(text);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  ASSERT_EQ(loaded->warnings.size(), 2u);
  EXPECT_TRUE(contains(loaded->warnings[0], "test.json: objects[0].radus: unknown key"))
      << loaded->warnings[0];
  EXPECT_TRUE(contains(loaded->warnings[1], "extra: unknown key")) << loaded->warnings[1];
  const std::string error = error_of(text, true);
  EXPECT_TRUE(contains(error, "objects[0].radus: unknown key")) << error;
}

TEST(SceneReader, AbsurdSizesAreRejected) {
  for (const char* size : {"[0, 0]", "[100000, 100000]", "[16384, 16384]", "[-5, 5]", "[1.5, 2]"}) {
    const std::string error = error_of(std::string(R"({"camera": {"size": )") + size + "}}");
    EXPECT_TRUE(contains(error, "camera.size")) << size << ": " << error;
  }
}

TEST(SceneReader, MissingMaterialIsAnError) {
  const std::string error = error_of(R"({"objects": [{"type": "box", "material": "gold"}]})");
  EXPECT_TRUE(contains(error, "objects[0].material: no material named 'gold'")) << error;
}

TEST(SceneReader, BadGeometryIsRejected) {
  struct Case {
    const char* object;
    const char* expected;
  };
  for (const Case& c : {
           Case{R"({"type": "sphere", "radius": -1})", "objects[0].radius"},
           Case{R"({"type": "sphere", "radius": 0})", "objects[0].radius"},
           Case{R"({"type": "sphere", "subdivision": 12})", "objects[0].subdivision"},
           Case{R"({"type": "box", "min": [0, 0, 0], "max": [1, 0, 1]})", "objects[0].max"},
           Case{R"({"type": "quad", "edge_u": [1, 0, 0], "edge_v": [2, 0, 0]})", "parallel"},
           Case{R"({"type": "disk", "normal": [0, 0, 0]})", "zero vector"},
           Case{R"({"type": "cylinder", "base": [0, 1, 0], "top": [0, 1, 0]})", "objects[0].top"},
           Case{R"({"type": "sphere", "scale": [1, 0, 1]})", "singular"},
           Case{R"({"type": "teapot"})", "unknown object type 'teapot'"},
           Case{R"({"radius": 1})", "objects[0].type: missing"},
           Case{R"({"type": "mesh"})", "objects[0].file"},
       }) {
    const std::string error = error_of(std::string(R"({"objects": [)") + c.object + "]}");
    EXPECT_TRUE(contains(error, c.expected)) << c.object << ": " << error;
  }
}

TEST(SceneReader, BadLightsAreRejected) {
  for (const char* light : {R"({"type": "point"})", R"({"type": "spot", "position": [0, 0, 0]})",
                            R"({"type": "spot", "position": [0, 0, 0], "spot_direction": [0, 0, 1],
                                "spot_cutoff": 120})",
                            R"({"type": "point", "position": [0, 0, 0], "attenuation": [0, 0, 0]})",
                            R"({"type": "laser"})", R"({"type": "directional"})"}) {
    const std::string error = error_of(std::string(R"({"lights": [)") + light + "]}");
    EXPECT_TRUE(contains(error, "lights[0]")) << light << ": " << error;
  }
}

TEST(SceneReader, CameraLooksSomewhere) {
  EXPECT_TRUE(contains(error_of(R"({"camera": {"eye": [0, 0, 1], "target": [0, 0, 1]}})"),
                       "camera.target"));
  EXPECT_TRUE(
      contains(error_of(R"({"camera": {"eye": [0, 1, 0], "target": [0, 0, 0]}})"), "camera.up"));
  EXPECT_TRUE(contains(error_of(R"({"camera": {"fov_y": 180}})"), "camera.fov_y"));
  EXPECT_TRUE(
      contains(error_of(R"({"camera": {"orthographic": [1, -1, -1, 1]}})"), "camera.orthographic"));
}

TEST(SceneReader, EveryExampleSceneReadsUnderStrict) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CANDELA_EXAMPLE_SCENES)) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    Result<LoadedScene> loaded = read_scene_file(entry.path().string(), ReadOptions{true});
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    EXPECT_FALSE(loaded->scene.objects.empty()) << entry.path();
    EXPECT_FALSE(loaded->scene.lights.empty()) << entry.path();
    EXPECT_FALSE(loaded->scene.description.empty()) << entry.path();
  }
  EXPECT_GE(scenes, 4);
}

TEST(SceneReader, MissingFileNamesIt) {
  Result<LoadedScene> loaded = read_scene_file("/nonexistent/scene.json");
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(contains(loaded.error(), "/nonexistent/scene.json: no such file")) << loaded.error();
  loaded = read_scene_file("/tmp");
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(contains(loaded.error(), "not a regular file")) << loaded.error();
}

}  // namespace
}  // namespace candela::scene
