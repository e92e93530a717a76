// The candela command line (DESIGN.md, "Command line"): parses with CLI11,
// runs the chosen subcommand, and maps parse failures onto the exit codes
// 0 success, 2 bad usage or bad input (cli_output.hpp). It lives in the
// library, in the CLI11 unity group, so main.cpp does not compile CLI11 a
// second time.
#include "command_line.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>

#include "cli_output.hpp"
#include "commands.hpp"
#include "option_checks.hpp"

namespace candela::cli {
namespace {

// The subcommand the parse had reached when it failed (the innermost one).
const CLI::App& failed_command(const CLI::App& app) {
  const CLI::App* command = &app;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().back();
  return *command;
}

// CLI11 names an option by its long name ("--output: /tmp is a directory");
// for an option with a short name too, both, so the message names what the
// user typed: "-o/--output: /tmp is a directory".
std::string with_every_name(const CLI::App& command, std::string message) {
  for (const CLI::Option* option : command.get_options()) {
    const std::string name = option->get_name();
    if (name.empty() || !message.starts_with(name + ":")) continue;
    std::string names = option->get_name(false, true);
    std::replace(names.begin(), names.end(), ',', '/');
    return names + message.substr(name.size());
  }
  return message;
}

}  // namespace

int run_command_line(int argc, char** argv, const char* version) {
  CLI::App app{"Candela: a software renderer for the classic graphics pipeline", "candela"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version);
  RunCommand render = add_render_command(app);
  RunCommand info = add_info_command(app);
  RunCommand compare = add_compare_command(app);
  RunCommand explain = add_explain_command(app);
  // --version everywhere (the "--help and --version everywhere").
  for (CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
    command->set_version_flag("--version", version);
  try {
    app.parse(arguments_for_parse(argc, argv));
  } catch (const CLI::CallForVersion&) {
    std::printf("candela %s\n", version);
    return kExitSuccess;
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help) == 0 ? kExitSuccess : kExitUsage;
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help) == 0 ? kExitSuccess : kExitUsage;
  } catch (const CLI::ParseError& error) {
    // A mistake inside a subcommand: one line saying it, then that
    // subcommand's usage line (its --help has the rest). Before any
    // subcommand: the main help, which lists the commands.
    const CLI::App& command = failed_command(app);
    if (&command != &app) return usage_error(command, with_every_name(command, error.what()));
    if (argc > 1 && argv[1][0] != '-')
      std::fprintf(stderr, "candela: error: unknown command '%s'\n", argv[1]);
    else
      std::fprintf(stderr, "candela: error: %s\n", error.what());
    std::fprintf(stderr, "%s", app.help().c_str());
    return kExitUsage;
  }
  if (app.got_subcommand("render")) return render();
  if (app.got_subcommand("info")) return info();
  if (app.got_subcommand("compare")) return compare();
  return explain();
}

}  // namespace candela::cli
