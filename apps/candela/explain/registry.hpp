// The explain pages: one table listing each algorithm page's name, one-line
// description, example usage and the function that declares its arguments.
// Consumes nothing; produces the table that the `explain` command, its
// `--list` and the tests all read (one table per fact, STYLE.md habit 5).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <span>
#include <string_view>

#include "core/image.hpp"
#include "core/result.hpp"

namespace candela::explain {

// Draws the page once its arguments are parsed. An Error means the arguments
// parsed but make no sense (the CLI reports it as bad input, exit 2).
using DrawPage = std::function<Result<ImageRgba8>()>;

struct ExplainPage {
  std::string_view name;
  std::string_view description;
  std::string_view usage;  // an example beyond the defaults, shown in --help
  // Adds the page's positional arguments and options to `command` and returns
  // the function that draws the page with the values CLI11 stored.
  DrawPage (*declare)(CLI::App& command);
};

std::span<const ExplainPage> explain_pages();

// The pages, one file each (explain/explain_<name>.cpp).
DrawPage declare_bresenham(CLI::App& command);
DrawPage declare_cohen_sutherland(CLI::App& command);
DrawPage declare_font(CLI::App& command);
DrawPage declare_liang_barsky(CLI::App& command);
DrawPage declare_overview(CLI::App& command);
DrawPage declare_scan_conversion(CLI::App& command);
DrawPage declare_sutherland_hodgman(CLI::App& command);
DrawPage declare_zbuffer_vs_painter(CLI::App& command);

}  // namespace candela::explain
