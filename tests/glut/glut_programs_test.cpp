// The GLUT programs of tests/glut/programs/, built against libcandela-glut
// exactly as a user builds them, run with the environment of DESIGN.md's
// "Headless GLUT" contract; their PNGs, exit codes and messages checked.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/png_io.hpp"

namespace candela::glut {
namespace {

namespace fs = std::filesystem;

struct ProgramRun {
  int status = -1;
  std::string out, err;
};

class GlutProgramTest : public ::testing::Test {
 protected:
  GlutProgramTest() {
    char pattern[] = "/tmp/candela-glut-XXXXXX";
    directory = ::mkdtemp(pattern);
  }
  ~GlutProgramTest() override { fs::remove_all(directory); }

  // Runs `program` in the scratch directory with `environment` ("NAME=value
  // …", shell syntax) and `arguments`.
  ProgramRun run(const std::string& program, const std::string& environment,
                 const std::string& arguments = "") {
    const std::string command = "cd '" + directory.string() + "' && env -u CANDELA_GLUT_FRAMES " +
                                "-u CANDELA_GLUT_OUTPUT -u CANDELA_GLUT_KEYS " + environment +
                                " '" + CANDELA_GLUT_PROGRAMS + "/" + program + "' " + arguments +
                                " > out.txt 2> err.txt";
    ProgramRun result;
    const int raw = std::system(command.c_str());
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = read_text("out.txt");
    result.err = read_text("err.txt");
    return result;
  }
  std::string read_text(const std::string& name) const {
    std::ifstream file(directory / name);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
  }
  ImageRgba8 image(const std::string& name) const {
    Result<ImageRgba8> read = read_png((directory / name).string());
    EXPECT_TRUE(read.ok()) << name;
    return read.ok() ? read.value() : ImageRgba8();
  }
  bool exists(const std::string& name) const { return fs::exists(directory / name); }

  fs::path directory;
};

bool is(Rgba8 pixel, int r, int g, int b) {
  return pixel.r == r && pixel.g == g && pixel.b == b;
}

TEST_F(GlutProgramTest, SingleBufferedFrameGoesToTheTitleByDefault) {
  const ProgramRun r = run("triangle", "");
  ASSERT_EQ(r.status, 0) << r.err;
  const ImageRgba8 picture = image("triangle.png");
  ASSERT_EQ(picture.width(), 64);
  ASSERT_EQ(picture.height(), 48);
  EXPECT_TRUE(is(picture.at(32, 24), 255, 0, 0));
  EXPECT_TRUE(is(picture.at(1, 1), 0, 0, 255));
}

// GLUT_MULTISAMPLE gives 4 samples (freeglut's default), "samples=8" 8:
// column 10, cut at x = 10.4, holds 2 of the 4 samples (x 0.125, 0.375) or
// 3 of the 8 (x 1/16, 3/16, 5/16).
TEST_F(GlutProgramTest, MultisampleWindowsResolveTheirSamples) {
  ProgramRun r = run("multisample", "");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "samples 4\n");
  ImageRgba8 picture = image("multisample.png");
  EXPECT_TRUE(is(picture.at(9, 4), 255, 255, 255));
  EXPECT_TRUE(is(picture.at(10, 4), 128, 128, 128));
  EXPECT_TRUE(is(picture.at(11, 4), 0, 0, 0));
  r = run("multisample", "", "string");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "samples 8\n");
  picture = image("multisample.png");
  EXPECT_TRUE(is(picture.at(10, 4), 96, 96, 96));
}

// Frame f reads floor(f · 1000 / 60) ms: the 100 ms timer first runs in
// frame 6 (100 ms) and again in frame 12 (200 ms).
TEST_F(GlutProgramTest, TimersRunOnTheSimulatedClockAndEveryFrameIsWritten) {
  const ProgramRun r = run("animate", "CANDELA_GLUT_FRAMES=14 CANDELA_GLUT_OUTPUT=frame%02d.png");
  ASSERT_EQ(r.status, 0) << r.err;
  for (int f = 0; f < 14; ++f)
    ASSERT_TRUE(exists("frame" + std::string(f < 10 ? "0" : "") + std::to_string(f) + ".png"));
  EXPECT_FALSE(exists("frame14.png"));
  EXPECT_TRUE(is(image("frame05.png").at(0, 0), 0, 8, 128));
  EXPECT_TRUE(is(image("frame06.png").at(0, 0), 20, 10, 128));
  EXPECT_TRUE(is(image("frame11.png").at(0, 0), 20, 18, 128));
  EXPECT_TRUE(is(image("frame12.png").at(0, 0), 40, 20, 128));
  EXPECT_TRUE(is(image("frame13.png").at(5, 5), 40, 21, 128));
}

TEST_F(GlutProgramTest, WithoutFrameNumberOnlyTheLastFrameIsWritten) {
  const ProgramRun r = run("animate", "CANDELA_GLUT_FRAMES=7 CANDELA_GLUT_OUTPUT=last.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(is(image("last.png").at(0, 0), 20, 10, 128));
  EXPECT_FALSE(exists("animate.png"));
}

TEST_F(GlutProgramTest, ScriptedKeysArriveOnePerFrame) {
  const ProgramRun r = run("keys",
                           "CANDELA_GLUT_FRAMES=10 CANDELA_GLUT_OUTPUT=k%d.png "
                           "CANDELA_GLUT_KEYS=r,UP,g,SHIFT+a,q");
  // 'q' calls glutLeaveMainLoop in frame 4: glutMainLoop returns, main
  // returns 5, and frame 4 is the last written.
  ASSERT_EQ(r.status, 5) << r.err;
  EXPECT_TRUE(is(image("k0.png").at(0, 0), 255, 0, 0));
  EXPECT_TRUE(is(image("k1.png").at(0, 0), 0, 0, 255));
  EXPECT_TRUE(is(image("k2.png").at(0, 0), 0, 255, 0));
  EXPECT_TRUE(is(image("k3.png").at(0, 0), 255, 255, 255));
  EXPECT_TRUE(exists("k4.png"));
  EXPECT_FALSE(exists("k5.png"));
}

TEST_F(GlutProgramTest, ProgramExitsFromAKeyCallbackWithItsOwnStatus) {
  const ProgramRun r = run("keys", "CANDELA_GLUT_KEYS=ESC");
  EXPECT_EQ(r.status, 7);
  EXPECT_FALSE(exists("keys.png"));
}

TEST_F(GlutProgramTest, SubWindowsAreCompositedAndReshapesApplyNextFrame) {
  const ProgramRun r = run("subwindow", "CANDELA_GLUT_FRAMES=2");
  ASSERT_EQ(r.status, 0) << r.err;
  const ImageRgba8 picture = image("subwindow.png");
  ASSERT_EQ(picture.width(), 80);
  ASSERT_EQ(picture.height(), 40);
  EXPECT_TRUE(is(picture.at(8, 8), 255, 0, 0));  // the sub-window's top-left pixel
  EXPECT_TRUE(is(picture.at(23, 23), 255, 0, 0));
  EXPECT_TRUE(is(picture.at(24, 24), 0, 0, 255));
  EXPECT_TRUE(is(picture.at(7, 10), 0, 0, 255));
}

// Each of the 24 cells (12 objects, solid and wire) holds its object: a
// good share of the cell differs from the background, and solid objects
// are shaded (their lit pixels are not all one colour).
TEST_F(GlutProgramTest, EveryGeometricObjectIsDrawn) {
  const ProgramRun r = run("glut_objects", "");
  ASSERT_EQ(r.status, 0) << r.err;
  const ImageRgba8 picture = image("shapes.png");
  ASSERT_EQ(picture.width(), 480);
  const Rgba8 background = picture.at(0, 0);
  for (int cell = 0; cell < 24; ++cell) {
    const int x0 = (cell % 6) * 80, y0 = (cell / 6) * 80;
    int covered = 0, lowest = 255, highest = 0;
    for (int y = y0; y < y0 + 80; ++y)
      for (int x = x0; x < x0 + 80; ++x) {
        const Rgba8 p = picture.at(x, y);
        if (p.r == background.r && p.g == background.g && p.b == background.b) continue;
        ++covered;
        lowest = std::min<int>(lowest, p.r);
        highest = std::max<int>(highest, p.r);
      }
    // Wire objects are a few lines: the sparsest, the tetrahedron, covers
    // 190 pixels of its cell; the smallest solid, the tetrahedron, 1124.
    EXPECT_GT(covered, cell < 12 ? 600 : 120) << "cell " << cell;
    if (cell < 12) {
      EXPECT_GT(highest - lowest, 40) << "solid cell " << cell << " is flat";
    }
  }
}

TEST_F(GlutProgramTest, GlutFlagsAreRemovedAndGeometryApplied) {
  const ProgramRun r = run("arguments", "", "-display :0 -geometry 30x20+5+6 -iconic keep -x");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "argc=3 keep -x size=30x20\n");
  const ImageRgba8 picture = image("arguments.png");
  EXPECT_EQ(picture.width(), 30);
  // Cleared with the default clear colour (0, 0, 0, 0): a window is opaque.
  EXPECT_EQ(picture.at(3, 3).a, 255);
}

TEST_F(GlutProgramTest, MissingDisplayCallbackIsGlutsFatalError) {
  const ProgramRun r = run("no_display", "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("No display callback registered for window 1"), std::string::npos) << r.err;
}

TEST_F(GlutProgramTest, WindowBeforeGlutInitIsGlutsFatalError) {
  const ProgramRun r = run("before_init", "");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("<glutCreateWindow> called without first calling 'glutInit'"),
            std::string::npos)
      << r.err;
}

TEST_F(GlutProgramTest, GlBeforeAWindowExistsIsNamedOnceAndIgnored) {
  const ProgramRun r = run("gl_before_window", "");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string message = "called with no current window";
  ASSERT_NE(r.err.find("freeglut ("), std::string::npos) << r.err;
  const size_t first = r.err.find(message);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(message, first + 1), std::string::npos) << "said once: " << r.err;
  const ImageRgba8 picture = image("gl_before_window.png");
  EXPECT_EQ(picture.at(12, 4).r, 0) << "the early glClearColor is lost";
  EXPECT_EQ(picture.at(2, 4).g, 255) << "the later one applies";
}

TEST_F(GlutProgramTest, BadSettingsAreNamedAndExitTwoWithoutOutput) {
  ProgramRun r = run("triangle", "CANDELA_GLUT_FRAMES=abc");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("CANDELA_GLUT_FRAMES must be a positive integer, not 'abc'"),
            std::string::npos)
      << r.err;
  r = run("triangle", "CANDELA_GLUT_KEYS=r,,g");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("CANDELA_GLUT_KEYS"), std::string::npos) << r.err;
  r = run("triangle", "CANDELA_GLUT_OUTPUT=missing/dir/out.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing/dir/out.png"), std::string::npos) << r.err;
  EXPECT_FALSE(exists("triangle.png"));
}

}  // namespace
}  // namespace candela::glut
