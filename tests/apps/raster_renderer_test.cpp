// The raster renderer of scenes: golden images of every example scene
// (small, so the suite stays fast), and properties that hold whatever the
// golden images say: colours where the scene puts them, the camera's
// projection, the shading modes, and independence of the thread count.
//
// CANDELA_UPDATE_GOLDEN=1 rewrites the golden images (look at them first).
#include "render/raster_renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/png_io.hpp"
#include "core/transform.hpp"
#include "demo/default_scene.hpp"
#include "image_output.hpp"
#include "scene/scene_reader.hpp"

namespace candela::render {
namespace {

scene::Scene load_example(const std::string& name) {
  Result<scene::LoadedScene> loaded =
      scene::read_scene_file(std::string(CANDELA_EXAMPLE_SCENES) + "/" + name, {true});
  EXPECT_TRUE(loaded.ok()) << loaded.error();
  return loaded.ok() ? loaded->scene : scene::Scene{};
}

ImageRgba8 render(const scene::Scene& scene, Shading shading, Vec2i size, int threads = 2) {
  return cli::encode_8bit(render_raster(scene, {shading, size, threads}).image, 1.0f);
}

struct GoldenCase {
  std::string scene;
  Shading shading;
  Vec2i size;
};

class GoldenImage : public ::testing::TestWithParam<GoldenCase> {};

// Golden images are compared with a tolerance for the last bit of float
// arithmetic: at most 0.2 % of the pixels may differ by more than 2 levels.
TEST_P(GoldenImage, MatchesTheCheckedInImage) {
  const GoldenCase& c = GetParam();
  const ImageRgba8 image = render(load_example(c.scene + ".json"), c.shading, c.size);
  const std::string golden_path =
      std::string(CANDELA_GOLDEN_DIR) + "/" + c.scene + "_" + shading_name(c.shading) + ".png";
  if (std::getenv("CANDELA_UPDATE_GOLDEN")) {
    ASSERT_TRUE(write_png(golden_path, image).ok());
  }
  Result<ImageRgba8> golden = read_png(golden_path);
  ASSERT_TRUE(golden.ok()) << golden.error();
  ASSERT_EQ(golden->width(), image.width());
  ASSERT_EQ(golden->height(), image.height());
  size_t off = 0;
  for (size_t i = 0; i < image.size(); ++i) {
    const Rgba8 a = image.data()[i], b = golden->data()[i];
    off += std::abs(a.r - b.r) > 2 || std::abs(a.g - b.g) > 2 || std::abs(a.b - b.b) > 2;
  }
  EXPECT_LE(off, image.size() / 500) << golden_path;
}

std::string golden_name(const ::testing::TestParamInfo<GoldenCase>& info) {
  std::string name = info.param.scene + "_" + shading_name(info.param.shading);
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, GoldenImage,
                         ::testing::Values(GoldenCase{"cornell-box", Shading::kGouraud, {96, 96}},
                                           GoldenCase{"spheres", Shading::kFlat, {128, 80}},
                                           GoldenCase{"spheres", Shading::kGouraud, {128, 80}},
                                           GoldenCase{"spheres", Shading::kPhong, {128, 80}},
                                           GoldenCase{"materials", Shading::kPhong, {128, 72}},
                                           GoldenCase{"torus", Shading::kGouraud, {128, 96}},
                                           GoldenCase{"pyramid", Shading::kPhong, {96, 72}}),
                         golden_name);

// The window pixel (x right, row 0 at the top) where a world point lands.
Vec2i project(const scene::Scene& scene, Vec3 world, Vec2i size, float near, float far) {
  const Vec4 clip = projection_matrix(scene.camera, size, near, far) *
                    (view_matrix(scene.camera) * Vec4(world, 1.0f));
  const float x = (clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(size.x);
  const float y = (clip.y / clip.w * 0.5f + 0.5f) * static_cast<float>(size.y);
  return {static_cast<int>(x), size.y - 1 - static_cast<int>(y)};
}

TEST(RasterRenderer, CornellBoxIsRedOnTheLeftGreenOnTheRightAndTheLightIsWhite) {
  const scene::Scene scene = load_example("cornell-box.json");
  const Vec2i size{64, 64};
  const ImageRgba8 image = render(scene, Shading::kGouraud, size);
  // The left wall is x = 556 (the camera looks along +z, so +x is on the left).
  const Rgba8 left = image.at(2, 32), right = image.at(61, 32);
  EXPECT_GT(left.r, 2 * left.g) << "left wall";
  EXPECT_GT(right.g, 2 * right.r) << "right wall";
  const Vec2i light = project(scene, scene.lights[0].position, size, 1.0f, 2000.0f);
  EXPECT_EQ(image.at(light.x, light.y), (Rgba8{255, 255, 255, 255})) << "emission clamps to white";
}

TEST(RasterRenderer, SpheresHaveTheirMaterialColoursAndTheBackgroundShows) {
  const scene::Scene scene = load_example("spheres.json");
  const Vec2i size{160, 100};
  const ImageRgba8 image = render(scene, Shading::kPhong, size);
  const Vec2i red = project(scene, {-2, 0.8f, 0}, size, 1.0f, 100.0f);
  const Vec2i blue = project(scene, {2, 0.8f, 0}, size, 1.0f, 100.0f);
  EXPECT_GT(image.at(red.x, red.y).r, 2 * image.at(red.x, red.y).b);
  EXPECT_GT(image.at(blue.x, blue.y).b, 2 * image.at(blue.x, blue.y).r);
  EXPECT_EQ(image.at(80, 0), to_rgba8({scene.background, 1.0f})) << "the sky is the background";
}

TEST(RasterRenderer, ShadingModesDiffer) {
  const scene::Scene scene = load_example("spheres.json");
  const Vec2i size{96, 60};
  const ImageRgba8 flat = render(scene, Shading::kFlat, size);
  const ImageRgba8 gouraud = render(scene, Shading::kGouraud, size);
  const ImageRgba8 phong = render(scene, Shading::kPhong, size);
  EXPECT_NE(flat, gouraud);
  EXPECT_NE(gouraud, phong);
}

TEST(RasterRenderer, OutputDoesNotDependOnTheThreadCount) {
  const scene::Scene scene = load_example("materials.json");
  const ImageRgba8 one = render(scene, Shading::kPhong, {96, 54}, 1);
  const ImageRgba8 three = render(scene, Shading::kPhong, {96, 54}, 3);
  EXPECT_EQ(one, three);
}

TEST(RasterRenderer, OrthographicBoxAndDefaultMaterial) {
  Result<scene::LoadedScene> loaded = scene::parse_scene(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "orthographic": [-1, 1, -1, 1]},
      "ambient": [0, 0, 0],
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "objects": [{"type": "quad", "corner": [-0.5, -1, 0], "edge_u": [1, 0, 0],
                   "edge_v": [0, 2, 0]}]})",
                                                         "ortho.json", ".");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const ImageRgba8 image = render(loaded->scene, Shading::kGouraud, {40, 40});
  // The quad covers x in [-0.5, 0.5] of the box [-1, 1]: the middle half of
  // the image, lit head-on with the default diffuse 0.8.
  EXPECT_EQ(image.at(20, 20), (Rgba8{204, 204, 204, 255}));
  EXPECT_EQ(image.at(2, 20), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(image.at(37, 20), (Rgba8{0, 0, 0, 255}));
}

TEST(RasterRenderer, MoreLightsThanGlAllowsWarns) {
  scene::Scene scene;
  for (int i = 0; i < 10; ++i) scene.lights.push_back(scene::Light{});
  RasterResult result = render_raster(scene, {Shading::kGouraud, {8, 8}, 1});
  EXPECT_EQ(result.lights_used, 8);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("first 8 of 10"), std::string::npos);
}

}  // namespace
}  // namespace candela::render

namespace candela::demo {
namespace {

TEST(DefaultScene, HasTheSubdividedSpheresTheThreeLightKindsAndAFloor) {
  const scene::Scene scene = default_scene();
  std::vector<int> levels;
  bool floor = false;
  for (const scene::Object& object : scene.objects) {
    if (const auto* sphere = std::get_if<scene::Sphere>(&object.shape))
      levels.push_back(sphere->subdivision);
    floor = floor || std::holds_alternative<scene::Plane>(object.shape);
  }
  EXPECT_EQ(levels, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_TRUE(floor);
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].type, scene::LightType::kPoint);
  EXPECT_EQ(scene.lights[1].type, scene::LightType::kDirectional);
  EXPECT_EQ(scene.lights[2].type, scene::LightType::kSpot);
  const ImageRgba8 image = cli::encode_8bit(
      render::render_raster(scene, {render::Shading::kPhong, {96, 60}, 2}).image, 1);
  EXPECT_EQ(image.at(48, 2), to_rgba8({scene.background, 1.0f}));
  EXPECT_NE(image.at(48, 58), image.at(48, 2)) << "the floor is drawn";
}

}  // namespace
}  // namespace candela::demo

namespace candela::render {
namespace {

TEST(RasterRenderer, SupersamplingAveragesTheCoverageOfEdgePixels) {
  // A quad whose left edge crosses pixel 9 of 40 in the middle (x = -0.525
  // of the box [-1, 1]); lit head-on it is 204 grey inside.
  Result<scene::LoadedScene> loaded = scene::parse_scene(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "orthographic": [-1, 1, -1, 1]},
      "ambient": [0, 0, 0],
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "objects": [{"type": "quad", "corner": [-0.525, -1, 0], "edge_u": [1, 0, 0],
                   "edge_v": [0, 2, 0]}]})",
                                                         "aa.json", ".");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const ImageRgba8 aliased =
      cli::encode_8bit(render_raster(loaded->scene, {Shading::kGouraud, {40, 40}, 1, 1}).image, 1);
  const ImageRgba8 smooth =
      cli::encode_8bit(render_raster(loaded->scene, {Shading::kGouraud, {40, 40}, 1, 4}).image, 1);
  ASSERT_EQ(smooth.width(), 40);
  EXPECT_TRUE(aliased.at(9, 20).r == 0 || aliased.at(9, 20).r == 204);
  EXPECT_EQ(smooth.at(9, 20).r, 102) << "half covered";
  EXPECT_EQ(smooth.at(20, 20), aliased.at(20, 20)) << "inside, every sample is the same";
}

}  // namespace
}  // namespace candela::render
