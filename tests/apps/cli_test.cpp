// Runs the built `candela` binary and checks the command-line contract of
// DESIGN.md: exit codes (0 success, 2 bad usage or input, 1 internal error),
// usage on stderr, the explain pages and the demo as valid, non-flat PNGs,
// and no output file left behind by a failed command.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/png_io.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

// Every page `candela explain --list` must offer; each must render with its
// defaults alone.
const std::vector<std::string> kExpectedPages = {
    "bresenham",       "cohen-sutherland",  "font", "liang-barsky", "overview",
    "scan-conversion", "sutherland-hodgman"};

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    directory_ =
        fs::temp_directory_path() / ("candela_cli_test_" + std::to_string(getpid())) / name;
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  fs::path path(const std::string& name) const { return directory_ / name; }

  // Runs candela with `args`, stdout and stderr captured through files.
  CliRun run(const std::vector<std::string>& args) const {
    std::vector<std::string> argv_strings = {CANDELA_CLI_PATH};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : argv_strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    fs::path out = path("stdout.txt"), err = path("stderr.txt");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    CliRun result;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0) {
      int status = 0;
      waitpid(pid, &status, 0);
      result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    posix_spawn_file_actions_destroy(&actions);
    result.out = slurp(out);
    result.err = slurp(err);
    return result;
  }

  fs::path directory_;
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A picture, not a blank: at least two distinct colours, and more than a
// handful of pixels away from the most common one.
void expect_valid_picture(const fs::path& file, int min_width, int min_height) {
  candela::Result<candela::ImageRgba8> image = candela::read_png(file.string());
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_GE(image->width(), min_width);
  EXPECT_GE(image->height(), min_height);
  candela::Rgba8 first = image->at(0, 0);
  size_t different = 0;
  for (size_t i = 0; i < image->size(); ++i) different += !(image->data()[i] == first);
  EXPECT_GT(different, image->size() / 100) << file << " is (almost) a single flat colour";
}

TEST_F(CliTest, HelpExitsZeroAndNamesTheCommands) {
  CliRun help = run({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(contains(help.out, "render")) << help.out;
  EXPECT_TRUE(contains(help.out, "explain")) << help.out;
  EXPECT_TRUE(contains(help.out, "info")) << help.out;
  EXPECT_TRUE(contains(help.out, "compare")) << help.out;
  EXPECT_EQ(run({"render", "--help"}).exit_code, 0);
  EXPECT_EQ(run({"info", "--help"}).exit_code, 0);
  EXPECT_EQ(run({"compare", "--help"}).exit_code, 0);
  EXPECT_EQ(run({"explain", "--help"}).exit_code, 0);
}

TEST_F(CliTest, NoCommandIsAUsageError) {
  CliRun none = run({});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(contains(none.err, "Usage")) << none.err;
}

TEST_F(CliTest, UnknownSubcommandIsAUsageError) {
  CliRun bogus = run({"frobnicate"});
  EXPECT_EQ(bogus.exit_code, 2);
  EXPECT_TRUE(contains(bogus.err, "Usage")) << bogus.err;
  EXPECT_TRUE(contains(bogus.err, "frobnicate")) << bogus.err;
}

TEST_F(CliTest, UnknownOptionIsAUsageErrorNot105) {
  CliRun bad = run({"render", "--no-such-option"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "Usage")) << bad.err;
}

TEST_F(CliTest, UnknownAlgorithmIsAUsageErrorListingTheAlgorithms) {
  CliRun bad = run({"explain", "quicksort"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "quicksort")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "usage")) << bad.err;
  for (const std::string& page : kExpectedPages) EXPECT_TRUE(contains(bad.err, page)) << page;
}

TEST_F(CliTest, ExplainWithoutAlgorithmIsAUsageError) {
  CliRun bad = run({"explain"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(contains(bad.err, "usage")) << bad.err;
}

TEST_F(CliTest, ListNamesEveryAlgorithmWithADescription) {
  CliRun list = run({"explain", "--list"});
  EXPECT_EQ(list.exit_code, 0);
  std::istringstream lines(list.out);
  std::set<std::string> listed;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string name, first_word;
    if (line.starts_with("  ") && (words >> name >> first_word)) listed.insert(name);
  }
  for (const std::string& page : kExpectedPages) EXPECT_TRUE(listed.count(page)) << page;
}

class CliPageTest : public CliTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(CliPageTest, RendersAPictureWithItsDefaults) {
  fs::path output = path(GetParam() + ".png");
  CliRun page = run({"explain", GetParam(), "-o", output.string()});
  ASSERT_EQ(page.exit_code, 0) << page.err;
  EXPECT_TRUE(contains(page.err, "wrote")) << "no summary line: " << page.err;
  expect_valid_picture(output, 200, 150);
}

TEST_P(CliPageTest, HelpExitsZero) {
  CliRun help = run({"explain", GetParam(), "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(contains(help.out, GetParam())) << help.out;
}

TEST_P(CliPageTest, BadArgumentsExitTwoAndLeaveNoFile) {
  fs::path output = path("fresh.png");
  CliRun bad =
      run({"explain", GetParam(), "not-a-number", "x", "y", "z", "w", "-o", output.string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_TRUE(contains(bad.err, "Usage")) << bad.err;
  EXPECT_FALSE(fs::exists(output));
}

TEST_F(CliTest, SegmentEndpointsComeAllFourOrNone) {
  for (const char* page : {"bresenham", "cohen-sutherland", "liang-barsky"}) {
    for (std::vector<std::string> partial : {std::vector<std::string>{"1", "2"}, {"1", "2", "3"}}) {
      fs::path output = path("partial.png");
      std::vector<std::string> args{"explain", page};
      args.insert(args.end(), partial.begin(), partial.end());
      args.insert(args.end(), {"-o", output.string()});
      CliRun bad = run(args);
      EXPECT_EQ(bad.exit_code, 2) << page << ": " << bad.err;
      EXPECT_TRUE(contains(bad.err, "requires")) << bad.err;
      EXPECT_FALSE(fs::exists(output));
    }
    CliRun good = run({"explain", page, "3", "4", "10", "6", "-o", path("whole.png").string()});
    EXPECT_EQ(good.exit_code, 0) << page << ": " << good.err;
  }
}

std::string page_test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Pages, CliPageTest, ::testing::ValuesIn(kExpectedPages), page_test_name);

TEST_F(CliTest, RenderWritesTheDemo) {
  fs::path output = path("x.png");
  CliRun render = run({"render", "-o", output.string()});
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_TRUE(contains(render.err, "wrote")) << render.err;
  expect_valid_picture(output, 800, 500);
}

TEST_F(CliTest, RenderHonoursSize) {
  fs::path output = path("small.png");
  ASSERT_EQ(run({"render", "-o", output.string(), "--size", "320x200"}).exit_code, 0);
  candela::Result<candela::ImageRgba8> image = candela::read_png(output.string());
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width(), 320);
  EXPECT_EQ(image->height(), 200);
}

TEST_F(CliTest, RenderRejectsBadSizeAndLeavesNoFile) {
  fs::path output = path("fresh.png");
  for (const char* size : {"0x10", "10", "axb", "10x", "99999x10", "-5x5"}) {
    CliRun bad = run({"render", "-o", output.string(), "--size", size});
    EXPECT_EQ(bad.exit_code, 2) << size;
    EXPECT_TRUE(contains(bad.err, "--size")) << bad.err;
    EXPECT_FALSE(fs::exists(output)) << size;
  }
}

TEST_F(CliTest, UnwritableOutputIsAnErrorAndLeavesNothing) {
  fs::path output = path("no_such_directory") / "x.png";
  CliRun render = run({"render", "-o", output.string()});
  EXPECT_NE(render.exit_code, 0);
  EXPECT_TRUE(contains(render.err, "x.png")) << render.err;
  EXPECT_FALSE(fs::exists(output.parent_path()));
}

}  // namespace
