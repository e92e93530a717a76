// The checks every subcommand's option values go through, as CLI11
// validators, so that a value is refused where it is parsed, before any work,
// with one line that names the option, the value and the limit or reason:
//
//   candela render: error: --exposure: nan is not a finite number (expected -20 to 20)
//   Usage: candela render [OPTIONS] [SCENE]
//
// CLI11 puts the option's name in front of the validator's message; the
// validator says the value and what was expected. Every numeric option uses
// number_in or whole_number_in (CLI::Range lets NaN through, and a failed
// conversion of an integer option is reported without its limits); every
// output file uses writable_output, which refuses a directory or a file that
// cannot be created before the render starts. The limits are listed in
// docs/cli.md, "Limits".
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace candela::cli {

// A finite number in [low, high] ("nan", "inf" and "1e999" are refused), or
// `word` when one is given (--gamma: "srgb" or a number).
CLI::Validator number_in(double low, double high, const std::string& word = {});
// A finite number greater than 0 and at most `high`.
CLI::Validator positive_number(double high);
// A whole number (decimal digits, optional sign) in [low, high].
CLI::Validator whole_number_in(long long low, long long high);
// WxH within the renderer's limits (cli_output.hpp: each side from 1 to
// kMaxImageSide, at most kMaxImagePixels in all).
CLI::Validator image_size();
// A file that write_file_atomically can create (core/file_io.hpp), whose
// extension is one of `extensions` (lower case, with the dot; none: any).
CLI::Validator writable_output(std::vector<std::string> extensions);

// argv[1..] for CLI::App::parse (which wants them reversed), with the words
// "-inf", "-infinity" and "-nan" (any case) that stand where a positional
// would given a leading space. CLI11 takes "-5" for a number but "-inf" for
// the short option -i, so `explain bresenham 0 0 9 -inf` would lose its Y1
// and blame X0 for needing it; " -inf" is a value, and the number checks
// refuse it, quoted without the space. After an option ("--exposure -inf")
// the word is left alone: CLI11 gives it to the option already.
std::vector<std::string> arguments_for_parse(int argc, char** argv);

// "candela explain bresenham": the subcommand's full name.
std::string command_name(const CLI::App& command);

// "Usage: candela render [OPTIONS] [SCENE]": the first line of the
// subcommand's help, with its full name.
std::string usage_line(const CLI::App& command);

// Prints "candela SUBCOMMAND: error: MESSAGE" and the usage line on stderr and
// returns kExitUsage: for the mistakes found after parsing (options that
// contradict each other, a default output that cannot be written).
int usage_error(const CLI::App& command, const std::string& message);

}  // namespace candela::cli
