// The candela subcommands. Each `add_*` declares a subcommand and its options
// on the main app and returns the function to run once parsing succeeded
// (returning the exit code, cli_output.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace candela::cli {

using RunCommand = std::function<int()>;

// `candela render [SCENE] [-o OUT] [--renderer R] [--shading S] [--size WxH] …`
RunCommand add_render_command(CLI::App& app);
// `candela info SCENE`
RunCommand add_info_command(CLI::App& app);
// `candela compare A.png B.png [--max D] [--heatmap OUT.png]`
RunCommand add_compare_command(CLI::App& app);
// `candela explain ALGORITHM [args] [-o OUT.png]`, `candela explain --list`
RunCommand add_explain_command(CLI::App& app);

}  // namespace candela::cli
