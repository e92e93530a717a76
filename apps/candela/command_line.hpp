// The whole candela command line as one call, for main.cpp and for tests that
// run it in process. Deliberately free of CLI11, which takes seconds to parse.
#pragma once

namespace candela::cli {

// Parses argv, runs the subcommand it names and returns the exit code
// (cli_output.hpp). `version` is what --version prints.
int run_command_line(int argc, char** argv, const char* version);

}  // namespace candela::cli
