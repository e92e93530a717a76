// The candela command line (DESIGN.md, "Command line").
#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"Candela: a software renderer for the classic graphics pipeline", "candela"};
  app.require_subcommand(1);
  app.add_subcommand("render", "render the built-in default scene");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  return 0;
}
