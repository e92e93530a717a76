// The command line refuses bad option values where it parses them
// (apps/candela/option_checks.hpp): every numeric option of every subcommand
// refuses NaN and infinities, every output option a directory or a file
// that cannot be created, --size anything beyond the renderer's limits. Each
// refusal exits 2 with one line naming the option, the value and the limit
// or reason, then the subcommand's usage line (not the whole help), and
// leaves no file behind. The options are found by walking the subcommands
// CLI11 declares, so an option added later is checked too.
#include <CLI/CLI.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "commands.hpp"
#include "core/image.hpp"
#include "image_output.hpp"

namespace {

using candela::testing::CliRun;
using candela::testing::contains;
namespace fs = std::filesystem;

class CliOptionChecksTest : public candela::testing::CliFixture {
 protected:
  // The files in the test's directory besides the captured stdout and stderr.
  std::vector<std::string> left_behind() const {
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
      const std::string name = entry.path().filename().string();
      if (name != "stdout.txt" && name != "stderr.txt") files.push_back(name);
    }
    return files;
  }

  // Exit 2, two lines on stderr: "candela COMMAND: error: …" holding every
  // one of `parts`, then "Usage: candela COMMAND …"; no help text; no file.
  void expect_refused(const CliRun& run, const std::string& command,
                      const std::vector<std::string>& parts, const std::string& context) const {
    SCOPED_TRACE(context);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    std::istringstream lines(run.err);
    std::vector<std::string> err_lines;
    for (std::string line; std::getline(lines, line);) err_lines.push_back(line);
    ASSERT_EQ(err_lines.size(), 2u) << run.err;
    EXPECT_TRUE(err_lines[0].starts_with("candela " + command + ": error: ")) << err_lines[0];
    for (const std::string& part : parts) EXPECT_TRUE(contains(err_lines[0], part)) << err_lines[0];
    EXPECT_TRUE(err_lines[1].starts_with("Usage: candela " + command)) << err_lines[1];
    EXPECT_FALSE(contains(run.err, "Options:")) << "the whole help was printed: " << run.err;
    EXPECT_TRUE(left_behind().empty()) << "left behind: " << left_behind().front();
  }
};

// The candela command line as CLI11 declares it, to walk its options.
struct DeclaredCommandLine {
  DeclaredCommandLine() {
    candela::cli::add_render_command(app);
    candela::cli::add_info_command(app);
    candela::cli::add_compare_command(app);
    candela::cli::add_explain_command(app);
  }
  CLI::App app{"candela", "candela"};
};

struct CommandPath {
  std::vector<std::string> words;  // {"explain", "bresenham"}
  const CLI::App* command;
};

void collect_commands(const CLI::App& app, std::vector<std::string> words,
                      std::vector<CommandPath>& out) {
  if (!words.empty()) out.push_back({words, &app});
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    std::vector<std::string> deeper = words;
    deeper.push_back(sub->get_name());
    collect_commands(*sub, deeper, out);
  }
}

bool is_numeric(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  return type.starts_with("INT") || type.starts_with("UINT") || type.starts_with("FLOAT");
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

// The arguments that give `bad` to `target` and harmless values to the
// positionals it needs (the others of X0 Y0 X1 Y1, compare's A and B), with
// the output sent into `directory`.
std::vector<std::string> arguments_for(const CommandPath& path, const CLI::Option& target,
                                       const std::string& bad, const fs::path& directory) {
  std::vector<std::string> args = path.words;
  for (const CLI::Option* positional :
       path.command->get_options([](const CLI::Option* o) { return o->get_positional(); })) {
    if (positional == &target)
      args.push_back(bad);
    else if (is_numeric(*positional))
      args.push_back("1");
    else if (positional->get_required())
      args.push_back((directory / "input.png").string());
  }
  if (path.command->get_option_no_throw("--output") != nullptr)
    args.insert(args.end(), {"-o", (directory / "out.png").string()});
  if (!target.get_positional()) {
    // Options of several values (--window X,Y,X,Y) get the bad one first.
    std::string value = bad;
    for (int i = 1; i < target.get_items_expected_min(); ++i) value += ",1";
    args.insert(args.end(), {target.get_name(), value});
  }
  return args;
}

TEST_F(CliOptionChecksTest, EveryNumericOptionRefusesNaNAndInfinities) {
  DeclaredCommandLine declared;
  std::vector<CommandPath> commands;
  collect_commands(declared.app, {}, commands);
  std::set<std::string> checked;
  for (const CommandPath& path : commands)
    for (const CLI::Option* option : path.command->get_options()) {
      if (!is_numeric(*option)) continue;
      const std::string name = option->get_name();
      checked.insert(joined(path.words) + " " + name);
      for (const std::string bad : {"nan", "inf", "-inf", "NaN", "1e999", "-1e999"}) {
        const CliRun run = this->run(arguments_for(path, *option, bad, directory_));
        expect_refused(run, joined(path.words), {name, "'" + bad + "'", "not a finite number"},
                       joined(path.words) + " " + name + " " + bad);
      }
    }
  // The walk found the options (it is not vacuous): some of each command.
  for (const std::string expected :
       {"render --exposure", "render --aa", "render --seed", "render --samples", "render --threads",
        "render --tolerance", "render --patch-size", "render --hemicube-resolution",
        "compare --max", "explain bresenham X0", "explain cohen-sutherland Y1",
        "explain liang-barsky --window", "explain scan-conversion --polygon",
        "explain sutherland-hodgman --window"})
    EXPECT_TRUE(checked.count(expected)) << expected << " was not among the numeric options";
}

TEST_F(CliOptionChecksTest, NumbersOutOfRangeOrNotWholeNameTheLimit) {
  expect_refused(run({"render", "--exposure", "21", "-o", path("x.png").string()}), "render",
                 {"--exposure", "'21'", "out of range", "-20 to 20"}, "exposure");
  expect_refused(run({"render", "--aa", "2.5", "-o", path("x.png").string()}), "render",
                 {"--aa", "'2.5'", "not a whole number", "1 to 8"}, "aa");
  expect_refused(run({"render", "--seed", "-1", "-o", path("x.png").string()}), "render",
                 {"--seed", "'-1'", "0 to 4294967295"}, "seed");
  expect_refused(run({"render", "--seed", "99999999999999999999", "-o", path("x.png").string()}),
                 "render", {"--seed", "out of range"}, "huge seed");
  expect_refused(run({"render", "--gamma", "nan", "-o", path("x.png").string()}), "render",
                 {"--gamma", "'nan'", "srgb or 0.1 to 10"}, "gamma");
  expect_refused(run({"render", "--patch-size", "0", "-o", path("x.png").string()}), "render",
                 {"--patch-size", "'0'", "above 0"}, "patch size");
  expect_refused(
      run({"explain", "bresenham", "0", "0", "2147483647", "1", "-o", path("x.png").string()}),
      "explain bresenham", {"X1", "'2147483647'", "-1000000 to 1000000"}, "bresenham");
}

TEST_F(CliOptionChecksTest, ExplainArgumentsThatDoNotFitTheDiagramGiveOneLineAndTheUsage) {
  for (const char* page : {"cohen-sutherland", "liang-barsky", "sutherland-hodgman"})
    expect_refused(run({"explain", page, "--window", "5,5,1,1", "-o", path("x.png").string()}),
                   std::string("explain ") + page, {"--window 5,5,1,1", "XMIN < XMAX"}, page);
  expect_refused(run({"explain", "bresenham", "0", "0", "100", "0", "-o", path("x.png").string()}),
                 "explain bresenham", {"up to 40 pixels", "101 x 1"}, "bresenham span");
}

TEST_F(CliOptionChecksTest, SizesBeyondTheLimitsAreRefusedNamingSize) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"16385x10", "each side from 1 to 16384"},
      {"10x16385", "each side from 1 to 16384"},
      {"16384x16384", "at most 67108864"},
      {"0x10", "each side from 1 to 16384"},
      {"10x0", "each side from 1 to 16384"},
      {"-5x5", "each side from 1 to 16384"},
      {"99999999999999999999x2", "each side from 1 to 16384"},
      {"axb", "not a size WxH"},
      {"10", "not a size WxH"}};
  for (const auto& [size, reason] : cases)
    expect_refused(run({"render", "-o", path("x.png").string(), "--size=" + size}), "render",
                   {"--size", "'" + size + "'", reason}, size);
  // The largest size the limits allow is accepted by the check (a 1-pixel
  // high strip keeps the render cheap).
  const CliRun wide = run({"render", "-o", path("wide.png").string(), "--size", "16384x1"});
  EXPECT_EQ(wide.exit_code, 0) << wide.err;
}

TEST_F(CliOptionChecksTest, SupersamplingBeyondTheLimitBlamesAaAndSaysWhereTheSizeCameFrom) {
  const CliRun big =
      run({"render", "-o", path("x.png").string(), "--size", "8192x8192", "--aa", "2"});
  expect_refused(big, "render", {"--aa 2", "8192x8192 (--size)", "16384x16384", "67108864"},
                 "aa 2");
}

TEST_F(CliOptionChecksTest, UnwritableOutputsAreRefusedBeforeAnyWork) {
  const std::string missing = (directory_ / "no_such_directory" / "a.png").string();
  struct Case {
    std::vector<std::string> args;
    std::string command, option;
  };
  std::vector<Case> cases = {
      {{"render", "-o"}, "render", "-o/--output"},
      {{"render", "--renderer", "radiosity", "-o", path("r.png").string(), "--radiosity-save"},
       "render",
       "--radiosity-save"},
      {{"compare", path("a.png").string(), path("b.png").string(), "--heatmap"},
       "compare",
       "--heatmap"},
  };
  for (const char* page : {"bresenham", "cohen-sutherland", "font", "liang-barsky", "overview",
                           "scan-conversion", "sutherland-hodgman", "zbuffer-vs-painter"})
    cases.push_back({{"explain", page, "-o"}, std::string("explain ") + page, "-o/--output"});
  for (const Case& c : cases) {
    const std::vector<std::pair<std::string, std::string>> targets = {
        {directory_.string(), "is a directory"},
        {"/proc/x.png", "cannot create a file in /proc"},
        {missing,
         "the directory " + (directory_ / "no_such_directory").string() + " does not exist"}};
    for (const auto& [target, reason] : targets) {
      std::vector<std::string> args = c.args;
      args.push_back(target);
      expect_refused(run(args), c.command, {c.option, target, reason}, joined(args));
    }
  }
  EXPECT_FALSE(fs::exists(directory_ / "no_such_directory"));
}

TEST_F(CliOptionChecksTest, UnknownOutputFormatsNameTheFormats) {
  expect_refused(run({"render", "-o", path("x.jpg").string()}), "render",
                 {"--output", "x.jpg", "'.jpg'", ".png, .ppm, .pfm or .exr"}, "render jpg");
  expect_refused(run({"explain", "font", "-o", path("x.ppm").string()}), "explain font",
                 {"--output", "'.ppm'", ".png"}, "explain ppm");
}

TEST_F(CliOptionChecksTest, AnUnwritableDefaultOutputIsRefusedWithoutBlamingMinusO) {
  // /proc takes no new files, whoever runs the test (root included).
  const CliRun render = run({"render", "--size", "8x8"}, "/proc");
  EXPECT_EQ(render.exit_code, 2) << render.err;
  EXPECT_TRUE(contains(render.err, "cannot write the default output: candela.png")) << render.err;
  EXPECT_FALSE(contains(render.err, "--output")) << render.err;
  EXPECT_FALSE(contains(render.err, "wrote")) << render.err;
  const CliRun page = run({"explain", "font"}, "/proc");
  EXPECT_EQ(page.exit_code, 2) << page.err;
  EXPECT_TRUE(contains(page.err, "cannot write the default output: font.png")) << page.err;
}

TEST_F(CliOptionChecksTest, RenderHelpListsEveryOutputFormat) {
  const CliRun help = run({"render", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const candela::cli::OutputFormat& format : candela::cli::kOutputFormats)
    EXPECT_TRUE(contains(help.out, format.extension)) << format.extension << "\n" << help.out;
}

TEST_F(CliOptionChecksTest, AFailedWriteLeavesNeitherTheFileNorATemporaryFile) {
  // The temporary file is made and written, then the rename over a
  // directory fails (EISDIR): it must be removed again.
  fs::create_directory(path("taken.png"));
  candela::ImageRgbaF image(4, 4);
  const candela::Status status = candela::cli::write_image(path("taken.png").string(), image);
  EXPECT_FALSE(status.ok());
  std::vector<std::string> files = left_behind();
  EXPECT_EQ(files, std::vector<std::string>{"taken.png"});
  EXPECT_TRUE(fs::is_directory(path("taken.png")));
}

}  // namespace
