// The candela executable: the command line of command_line.cpp, with every
// escaped exception mapped to exit code 1, internal error.
#include <cstdio>
#include <exception>

#include "cli_output.hpp"
#include "command_line.hpp"

int main(int argc, char** argv) {
  try {
    return candela::cli::run_command_line(argc, argv, CANDELA_VERSION_STRING);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "candela: internal error: %s\n", error.what());
  } catch (...) {
    std::fprintf(stderr, "candela: internal error\n");
  }
  return candela::cli::kExitInternalError;
}
