// The scene commands of the candela command line, run as a user runs them:
// `render SCENE` in each output format, `info`, `compare`, `--version`, and
// every kind of bad input: exit code 2, a message naming the file and the
// place, and no output file left behind.
#include <ImfRgbaFile.h>

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "core/png_io.hpp"

namespace {

using candela::testing::CliRun;
using candela::testing::contains;
using candela::testing::slurp;
namespace fs = std::filesystem;

const std::string kScenes = CANDELA_EXAMPLE_SCENES;

class CliSceneTest : public candela::testing::CliFixture {
 protected:
  // Renders `scene` (a path) and expects exit 2, `expected` in the message,
  // and no output file.
  void expect_rejected(const std::string& scene, const std::string& expected,
                       std::vector<std::string> extra = {}) const {
    const fs::path output = path("out.png");
    std::vector<std::string> args = {"render", scene, "-o", output.string(), "--size", "16x16"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << scene << ": " << r.err;
    EXPECT_TRUE(contains(r.err, expected)) << "expected '" << expected << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(output)) << scene;
  }
};

TEST_F(CliSceneTest, VersionExitsZero) {
  const CliRun r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(contains(r.out, "candela 0.")) << r.out;
  for (const char* command : {"render", "info", "compare", "explain"}) {
    const CliRun sub = run({command, "--version"});
    EXPECT_EQ(sub.exit_code, 0) << command << ": " << sub.err;
    EXPECT_TRUE(contains(sub.out, "candela 0.")) << command << ": " << sub.out;
  }
}

TEST_F(CliSceneTest, RendersAnExampleSceneWithASummary) {
  const fs::path output = path("spheres.png");
  const CliRun r = run({"render", kScenes + "/spheres.json", "-o", output.string(), "--size",
                        "64x40", "--shading", "phong", "--threads", "2", "--strict"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "wrote")) << r.err;
  EXPECT_TRUE(contains(r.err, "raster phong")) << r.err;
  EXPECT_TRUE(contains(r.err, "triangles")) << r.err;
  candela::Result<candela::ImageRgba8> image = candela::read_png(output.string());
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width(), 64);
  EXPECT_EQ(image->height(), 40);
}

TEST_F(CliSceneTest, WritesPpmAndPfmByExtension) {
  const CliRun ppm = run(
      {"render", kScenes + "/cornell-box.json", "-o", path("box.ppm").string(), "--size", "20x10"});
  ASSERT_EQ(ppm.exit_code, 0) << ppm.err;
  const std::string ppm_bytes = slurp(path("box.ppm"));
  EXPECT_TRUE(ppm_bytes.starts_with("P6\n20 10\n255\n")) << ppm_bytes.substr(0, 16);
  EXPECT_EQ(ppm_bytes.size(), std::string("P6\n20 10\n255\n").size() + 20 * 10 * 3);
  const CliRun pfm = run(
      {"render", kScenes + "/cornell-box.json", "-o", path("box.pfm").string(), "--size", "20x10"});
  ASSERT_EQ(pfm.exit_code, 0) << pfm.err;
  const std::string pfm_bytes = slurp(path("box.pfm"));
  EXPECT_TRUE(pfm_bytes.starts_with("PF\n20 10\n-1.0\n")) << pfm_bytes.substr(0, 16);
  EXPECT_EQ(pfm_bytes.size(), std::string("PF\n20 10\n-1.0\n").size() + 20 * 10 * 3 * 4);
}

// The display stage's options: an RGB332 display holds 8 red, 8 green and 4
// blue levels; dithering keeps to them too; sRGB and a power-law gamma
// brighten the mid-tones; bad values are usage errors leaving no file.
TEST_F(CliSceneTest, DisplayStageOptions) {
  auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "render", kScenes + "/spheres.json", "-o", path(name).string(), "--size", "64x40"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return candela::read_png(path(name).string()).value();
  };
  auto levels = [](const candela::ImageRgba8& image, int channel) {
    std::set<int> seen;
    for (size_t i = 0; i < image.size(); ++i) {
      const candela::Rgba8 p = image.data()[i];
      seen.insert(channel == 0 ? p.r : channel == 1 ? p.g : p.b);
    }
    return seen.size();
  };
  for (const char* dither : {"none", "ordered", "floyd-steinberg"}) {
    const candela::ImageRgba8 image = render(std::string("rgb332_") + dither + ".png",
                                             {"--display", "rgb332", "--dither", dither});
    EXPECT_LE(levels(image, 0), 8u) << dither;
    EXPECT_LE(levels(image, 2), 4u) << dither;
  }
  const candela::ImageRgba8 linear = render("linear.png", {});
  EXPECT_GT(levels(linear, 0), 40u);
  const candela::ImageRgba8 srgb = render("srgb.png", {"--gamma", "srgb"});
  const candela::ImageRgba8 gamma = render("gamma.png", {"--gamma", "2.2"});
  long long sum_linear = 0, sum_srgb = 0, sum_gamma = 0;
  for (size_t i = 0; i < linear.size(); ++i) {
    sum_linear += linear.data()[i].g;
    sum_srgb += srgb.data()[i].g;
    sum_gamma += gamma.data()[i].g;
  }
  EXPECT_GT(sum_srgb, sum_linear);
  EXPECT_GT(sum_gamma, sum_linear);
  // Tone curves compress the bright end: Reinhard darkens every lit pixel,
  // a stop of exposure brightens.
  const candela::ImageRgba8 reinhard = render("reinhard.png", {"--tonemap", "reinhard"});
  const candela::ImageRgba8 brighter = render("exposure.png", {"--exposure", "1"});
  const candela::ImageRgba8 aces = render("aces.png", {"--tonemap", "aces"});
  long long sum_reinhard = 0, sum_brighter = 0, sum_aces = 0;
  for (size_t i = 0; i < linear.size(); ++i) {
    EXPECT_LE(reinhard.data()[i].g, linear.data()[i].g);
    sum_reinhard += reinhard.data()[i].g;
    sum_brighter += brighter.data()[i].g;
    sum_aces += aces.data()[i].g;
  }
  EXPECT_LT(sum_reinhard, sum_linear);
  EXPECT_GT(sum_brighter, sum_linear);
  EXPECT_NE(sum_aces, sum_linear);
  for (std::vector<std::string> bad : {std::vector<std::string>{"--gamma", "0"},
                                       {"--gamma", "srgbx"},
                                       {"--gamma", "2.2x"},
                                       {"--display", "rgb444"},
                                       {"--dither", "random"},
                                       {"--tonemap", "filmic"},
                                       {"--exposure", "40"}}) {
    std::vector<std::string> args = {"render", kScenes + "/spheres.json", "-o",
                                     path("bad.png").string()};
    args.insert(args.end(), bad.begin(), bad.end());
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1] << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("bad.png")));
  }
}

TEST_F(CliSceneTest, JitteredSamplesAreSummarizedAndBounded) {
  const CliRun r = run({"render", kScenes + "/cornell-box.json", "-o", path("a.png").string(),
                        "--size", "32x32", "--samples", "9", "--seed", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "9 jittered samples (seed 5)")) << r.err;
  for (const char* bad : {"0", "257", "x"}) {
    const CliRun b = run(
        {"render", kScenes + "/cornell-box.json", "-o", path("b.png").string(), "--samples", bad});
    EXPECT_EQ(b.exit_code, 2) << bad;
    EXPECT_FALSE(fs::exists(path("b.png")));
  }
}

// OpenEXR keeps the floats (as half): read back, the pixels equal the
// PFM's to half precision, and the top row is the image's top.
TEST_F(CliSceneTest, WritesOpenExrThatReadsBackAsThePfm) {
  for (const char* name : {"box.exr", "box.pfm"}) {
    const CliRun r = run(
        {"render", kScenes + "/cornell-box.json", "-o", path(name).string(), "--size", "24x16"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  Imf::RgbaInputFile exr(path("box.exr").c_str());
  const Imath::Box2i window = exr.dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, 24);
  ASSERT_EQ(window.max.y - window.min.y + 1, 16);
  std::vector<Imf::Rgba> pixels(24 * 16);
  exr.setFrameBuffer(pixels.data(), 1, 24);
  exr.readPixels(window.min.y, window.max.y);
  const std::string pfm = slurp(path("box.pfm"));
  const size_t header = std::string("PF\n24 16\n-1.0\n").size();
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) {
      float rgb[3];
      std::memcpy(rgb, pfm.data() + header + (static_cast<size_t>(15 - y) * 24 + x) * 12, 12);
      const Imf::Rgba& p = pixels[static_cast<size_t>(y) * 24 + x];
      EXPECT_NEAR(float(p.r), rgb[0], 2e-3f) << x << "," << y;
      EXPECT_NEAR(float(p.b), rgb[2], 2e-3f) << x << "," << y;
      EXPECT_EQ(float(p.a), 1.0f);
    }
}

TEST_F(CliSceneTest, UnsupportedOutputFormatsAreRejectedBeforeRendering) {
  for (const char* name : {"out.tiff", "out.jpg", "out"}) {
    const CliRun r = run({"render", kScenes + "/spheres.json", "-o", path(name).string()});
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_TRUE(contains(r.err, name)) << r.err;
    EXPECT_FALSE(fs::exists(path(name)));
  }
}

TEST_F(CliSceneTest, RayTracersRenderAndSummarize) {
  for (const char* renderer : {"raytrace", "pathtrace"}) {
    const CliRun r = run({"render", kScenes + "/spheres.json", "--renderer", renderer, "-o",
                          path("rt.png").string(), "--size", "24x16", "--samples", "2"});
    EXPECT_EQ(r.exit_code, 0) << renderer << ": " << r.err;
    EXPECT_TRUE(contains(r.err, renderer)) << r.err;
    EXPECT_TRUE(contains(r.err, "Mrays/s")) << r.err;
    EXPECT_TRUE(fs::exists(path("rt.png")));
    fs::remove(path("rt.png"));
  }
}

TEST_F(CliSceneTest, RadiositySolvesSavesAndReloadsItsSolution) {
  const std::string solution = path("box.radiosity.json").string();
  const CliRun solved = run({"render", kScenes + "/cornell-box.json", "--renderer", "radiosity",
                             "-o", path("rad.pfm").string(), "--size", "24x16", "--patch-size",
                             "300", "--tolerance", "0.05", "--radiosity-save", solution});
  EXPECT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_TRUE(contains(solved.err, "iterations")) << solved.err;
  EXPECT_TRUE(contains(solved.err, "patches")) << solved.err;
  EXPECT_TRUE(fs::exists(path("rad.pfm")));
  ASSERT_TRUE(fs::exists(solution));
  const CliRun loaded =
      run({"render", kScenes + "/cornell-box.json", "--renderer", "radiosity", "-o",
           path("again.png").string(), "--size", "24x16", "--radiosity-load", solution});
  EXPECT_EQ(loaded.exit_code, 0) << loaded.err;
  EXPECT_TRUE(contains(loaded.err, "solution")) << loaded.err;
  EXPECT_TRUE(fs::exists(path("again.png")));
  // A file that is not a solution: bad input, no image.
  const CliRun bad =
      run({"render", kScenes + "/cornell-box.json", "--renderer", "radiosity", "-o",
           path("bad.png").string(), "--radiosity-load", kScenes + "/cornell-box.json"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "format")) << bad.err;
  EXPECT_FALSE(fs::exists(path("bad.png")));
}

TEST_F(CliSceneTest, UnknownRenderersAndShadingsAreRejected) {
  const CliRun bogus = run({"render", kScenes + "/spheres.json", "--renderer", "magic"});
  EXPECT_EQ(bogus.exit_code, 2);
  const CliRun shading = run({"render", kScenes + "/spheres.json", "--shading", "toon"});
  EXPECT_EQ(shading.exit_code, 2);
}

TEST_F(CliSceneTest, AMissingOutputDirectoryIsBadUsageFoundBeforeRendering) {
  const fs::path output = path("no_such_directory") / "x.png";
  const CliRun r = run({"render", kScenes + "/spheres.json", "-o", output.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "does not exist")) << r.err;
  EXPECT_FALSE(contains(r.err, "wrote")) << r.err;
  EXPECT_FALSE(fs::exists(output.parent_path()));
}

TEST_F(CliSceneTest, MissingAndUnreadableScenes) {
  expect_rejected(path("nowhere.json").string(), "nowhere.json: no such file");
  expect_rejected(directory_.string(), "not a regular file");
}

TEST_F(CliSceneTest, MalformedJsonNamesTheFileAndLine) {
  const std::string scene = write("broken.json", "{\n  \"objects\": [\n    {\"type\": }\n  ]\n}\n");
  expect_rejected(scene, "broken.json: malformed JSON");
  expect_rejected(scene, "line 3");
}

TEST_F(CliSceneTest, WrongTypesNameTheJsonPath) {
  expect_rejected(write("t.json", R"({"objects": [{"type": "sphere", "radius": [1]}]})"),
                  "t.json: objects[0].radius: expected a number");
  expect_rejected(write("c.json", R"({"camera": {"fov_y": "wide"}})"), "camera.fov_y");
}

TEST_F(CliSceneTest, NonFiniteNumbersAreRejected) {
  expect_rejected(write("nan.json", R"({"ambient": [NaN, 0, 0]})"), "malformed JSON");
  expect_rejected(write("inf.json", R"({"ambient": [1e400, 0, 0]})"), "inf.json");
  expect_rejected(write("huge.json", R"({"camera": {"eye": [0, 0, 1e35]}})"), "camera.eye[2]");
}

TEST_F(CliSceneTest, AbsurdSizesAreRejected) {
  expect_rejected(write("zero.json", R"({"camera": {"size": [0, 0]}})"), "camera.size");
  expect_rejected(write("big.json", R"({"camera": {"size": [100000, 100000]}})"), "camera.size");
  const CliRun r = run({"render", kScenes + "/spheres.json", "--size", "100000x100000", "-o",
                        path("out.png").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(CliSceneTest, AntialiasingIsBoundedAndSummarized) {
  const CliRun good = run({"render", kScenes + "/spheres.json", "-o", path("aa.png").string(),
                           "--size", "32x20", "--aa", "3"});
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_TRUE(contains(good.err, "3x3 samples")) << good.err;
  const CliRun big = run({"render", kScenes + "/spheres.json", "-o", path("big.png").string(),
                          "--size", "8000x100", "--aa", "4"});
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_TRUE(contains(big.err, "--aa 4")) << big.err;
  EXPECT_FALSE(fs::exists(path("big.png")));
  EXPECT_EQ(run({"render", "--aa", "0"}).exit_code, 2);
}

TEST_F(CliSceneTest, MissingMaterialIsRejected) {
  expect_rejected(write("m.json", R"({"objects": [{"type": "box", "material": "unobtainium"}]})"),
                  "objects[0].material: no material named 'unobtainium'");
}

TEST_F(CliSceneTest, UnknownKeysWarnAndFailUnderStrict) {
  const std::string scene =
      write("u.json", R"({"objects": [{"type": "sphere", "colour": [1, 0, 0]}]})");
  const CliRun lenient = run({"render", scene, "-o", path("u.png").string(), "--size", "16x16"});
  EXPECT_EQ(lenient.exit_code, 0) << lenient.err;
  EXPECT_TRUE(contains(lenient.err, "warning: " + scene + ": objects[0].colour: unknown key"))
      << lenient.err;
  fs::remove(path("u.png"));
  expect_rejected(scene, "objects[0].colour: unknown key", {"--strict"});
}

TEST_F(CliSceneTest, BadObjFacesNameTheObjFileAndLine) {
  write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 9\n");
  expect_rejected(write("z.json", R"({"objects": [{"type": "mesh", "file": "zero.obj"}]})"),
                  "zero.obj:4: face vertex index 0");
  expect_rejected(write("r.json", R"({"objects": [{"type": "mesh", "file": "range.obj"}]})"),
                  "range.obj:5: face vertex index 9 is out of range");
  expect_rejected(write("n.json", R"({"objects": [{"type": "mesh", "file": "none.obj"}]})"),
                  "objects[0].file");
}

TEST_F(CliSceneTest, InfoDescribesTheScene) {
  const CliRun r = run({"info", kScenes + "/spheres.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "lights: 3 (1 directional, 1 point, 1 spot)")) << r.out;
  EXPECT_TRUE(contains(r.out, "objects: 4 (1 plane, 3 sphere)")) << r.out;
  EXPECT_TRUE(contains(r.out, "raster: 17408 triangles")) << r.out;
  EXPECT_TRUE(contains(r.out, "bounds:")) << r.out;
  const CliRun box = run({"info", kScenes + "/cornell-box.json"});
  ASSERT_EQ(box.exit_code, 0) << box.err;
  EXPECT_TRUE(contains(box.out, "1 emissive")) << box.out;
  EXPECT_TRUE(contains(box.out, "area lights as point lights")) << box.out;
  const CliRun bad = run({"info", write("b.json", "{")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "b.json: malformed JSON")) << bad.err;
  EXPECT_EQ(run({"info"}).exit_code, 2);
}

TEST_F(CliSceneTest, CompareReportsDifferencesAndHonoursMax) {
  const std::string a = path("a.png").string(), b = path("b.png").string();
  ASSERT_EQ(run({"render", kScenes + "/spheres.json", "-o", a, "--size", "32x20"}).exit_code, 0);
  ASSERT_EQ(
      run({"render", kScenes + "/spheres.json", "-o", b, "--size", "32x20", "--shading", "flat"})
          .exit_code,
      0);
  const CliRun same = run({"compare", a, a, "--max", "0"});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  EXPECT_TRUE(contains(same.out, "max 0")) << same.out;
  EXPECT_TRUE(contains(same.out, "psnr inf")) << same.out;
  const CliRun different = run({"compare", a, b, "--heatmap", path("heat.png").string()});
  EXPECT_EQ(different.exit_code, 0) << different.err;
  EXPECT_FALSE(contains(different.out, "max 0,")) << different.out;
  EXPECT_TRUE(fs::exists(path("heat.png")));
  const CliRun over = run({"compare", a, b, "--max", "0"});
  EXPECT_EQ(over.exit_code, 1) << over.err;
  EXPECT_TRUE(contains(over.err, "--max 0")) << over.err;
  const std::string small = path("small.png").string();
  ASSERT_EQ(run({"render", kScenes + "/spheres.json", "-o", small, "--size", "8x8"}).exit_code, 0);
  const CliRun sizes = run({"compare", a, small});
  EXPECT_EQ(sizes.exit_code, 2);
  EXPECT_TRUE(contains(sizes.err, "32x20")) << sizes.err;
  const CliRun missing = run({"compare", a, path("missing.png").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.err, "missing.png")) << missing.err;
}

}  // namespace
