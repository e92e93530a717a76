// `candela explain`: one CLI11 subcommand per page of explain/registry.hpp,
// so each page gets its own arguments, defaults and --help.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_output.hpp"
#include "commands.hpp"
#include "core/file_io.hpp"
#include "explain/registry.hpp"
#include "option_checks.hpp"

namespace candela::cli {
namespace {

struct PageCommand {
  const explain::ExplainPage* page = nullptr;
  CLI::App* command = nullptr;
  explain::DrawPage draw;
  std::string output;
};

struct ExplainState {
  CLI::App* explain = nullptr;
  bool list = false;
  std::vector<PageCommand> pages;
};

void print_list(std::FILE* out) {
  for (const explain::ExplainPage& page : explain::explain_pages())
    std::fprintf(out, "  %-20.*s %.*s\n", static_cast<int>(page.name.size()), page.name.data(),
                 static_cast<int>(page.description.size()), page.description.data());
}

int run_explain(ExplainState& state) {
  for (PageCommand& page : state.pages) {
    if (page.command->count() == 0) continue;
    auto started = std::chrono::steady_clock::now();
    // A given -o was checked as it was parsed; the default one is checked here.
    if (page.command->count("--output") == 0)
      if (Status writable = check_writable(page.output); !writable)
        return usage_error(*page.command, "cannot write the default output: " + writable.error() +
                                              " (choose another with -o)");
    Result<ImageRgba8> image = page.draw();
    if (!image) return usage_error(*page.command, image.error());
    return write_result(page.output, image.value(), page.page->name, started);
  }
  if (state.list) {
    std::printf("Algorithms (candela explain NAME --help for their arguments):\n");
    print_list(stdout);
    return kExitSuccess;
  }
  std::vector<std::string> extras = state.explain->remaining();
  if (extras.empty())
    std::fprintf(stderr, "candela explain: error: name an algorithm\n");
  else
    std::fprintf(stderr, "candela explain: error: unknown algorithm or option '%s'\n",
                 extras.front().c_str());
  std::fprintf(stderr, "usage: candela explain ALGORITHM [args] [-o OUT.png]\nalgorithms:\n");
  print_list(stderr);
  return kExitUsage;
}

}  // namespace

RunCommand add_explain_command(CLI::App& app) {
  auto state = std::make_shared<ExplainState>();
  state->explain = app.add_subcommand("explain", "draw an algorithm step by step, as a PNG");
  state->explain->add_flag("--list", state->list, "list the algorithms with a line on each");
  state->explain->require_subcommand(0, 1);
  for (const explain::ExplainPage& page : explain::explain_pages()) {
    PageCommand entry;
    entry.page = &page;
    entry.command =
        state->explain->add_subcommand(std::string(page.name), std::string(page.description));
    entry.output = std::string(page.name) + ".png";
    entry.command->footer("example: " + std::string(page.usage));
    state->pages.push_back(std::move(entry));
  }
  // Declared after the loop: CLI11 stores the option targets by address, so
  // the vector must not reallocate any more.
  for (PageCommand& entry : state->pages) {
    entry.command->add_option("-o,--output", entry.output, "output PNG")
        ->check(writable_output({".png"}))
        ->capture_default_str();
    entry.draw = entry.page->declare(*entry.command);
  }
  // Unknown names land in remaining() so that run_explain can say which one.
  state->explain->allow_extras();
  return [state] { return run_explain(*state); };
}

}  // namespace candela::cli
