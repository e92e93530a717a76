// gl_compare_driver: runs each gl_compare workload built against Mesa's
// OSMesa (llvmpipe) and against Candela side by side, alternating the two,
// and prints DESIGN.md's JSON lines: per implementation the median rate,
// then impl "candela/mesa" with metric "speedup" (= candela rate / mesa
// rate, both medians) and "image_max_block_diff" (the largest difference of
// the two final images' 32x32-block channel means, 0..255).
//
// Consumes: the workload executables <bin-dir>/<workload>_mesa and
// <workload>_candela (see workload_common.h for their output).
// Produces: JSON lines on stdout, a readable table on stderr; exit status 1
// when a program fails or an image differs by more than --tolerance.
//
// Usage: gl_compare_driver [--runs N] [--threads 1,2] [--workload NAME]
//                          [--tolerance LEVELS] [--bin-dir DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../json_lines.hpp"

#ifndef CANDELA_GL_COMPARE_BIN_DIR
#define CANDELA_GL_COMPARE_BIN_DIR "."
#endif

namespace {

const std::vector<std::string> kWorkloads = {
    "small_triangles", "large_triangles",  "mesh_elements",     "lines",
    "display_list",    "pixel_rectangles", "blended_triangles", "textured_triangles"};

struct Options {
  int runs = 7;
  std::vector<int> threads = {1, 2};
  std::string only_workload;
  double tolerance = 12.0;
  std::string bin_dir = CANDELA_GL_COMPARE_BIN_DIR;
};

struct RunResult {
  double seconds = 0.0;
  double work = 0.0;
  std::string unit;
  std::vector<int> grid;
};

struct Summary {
  std::string workload;
  int threads = 0;
  std::string unit;
  double mesa_rate = 0.0;
  double candela_rate = 0.0;
  double image_diff = 0.0;
};

std::optional<RunResult> parse_output(const std::string& text) {
  std::istringstream in(text);
  RunResult result;
  std::string key;
  int blocks = 0;
  if (!(in >> key >> result.seconds) || key != "seconds") return std::nullopt;
  if (!(in >> key >> result.work >> result.unit) || key != "work") return std::nullopt;
  if (!(in >> key >> blocks) || key != "grid" || blocks <= 0) return std::nullopt;
  result.grid.resize(static_cast<size_t>(blocks * blocks * 3));
  for (int& value : result.grid) {
    if (!(in >> value)) return std::nullopt;
  }
  if (result.seconds <= 0.0) return std::nullopt;
  return result;
}

// Runs one program with both thread variables set (each implementation reads
// its own) and GALLIUM_DRIVER=llvmpipe for Mesa.
std::optional<RunResult> run_program(const std::string& path, int threads) {
  std::string command = "env GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=" + std::to_string(threads) +
                        " CANDELA_THREADS=" + std::to_string(threads) + " '" + path + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return std::nullopt;
  std::string text;
  char chunk[4096];
  size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, pipe)) > 0) text.append(chunk, got);
  int status = pclose(pipe);
  if (status != 0) {
    std::fprintf(stderr, "gl_compare: %s exited with status %d\n", path.c_str(), status);
    return std::nullopt;
  }
  auto result = parse_output(text);
  if (!result) std::fprintf(stderr, "gl_compare: cannot parse the output of %s\n", path.c_str());
  return result;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double max_block_diff(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return 255.0;
  int worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

// Alternates Mesa and Candela (swapping which goes first each round, so a
// drift in machine load hits both alike) and reduces each to its median.
std::optional<Summary> compare_workload(const Options& options, const std::string& workload,
                                        int threads) {
  const std::string mesa_path = options.bin_dir + "/" + workload + "_mesa";
  const std::string candela_path = options.bin_dir + "/" + workload + "_candela";
  std::vector<double> mesa_rates, candela_rates;
  RunResult mesa_last, candela_last;
  for (int round = 0; round < options.runs; ++round) {
    for (int k = 0; k < 2; ++k) {
      bool mesa_turn = (k == 0) == (round % 2 == 0);
      auto result = run_program(mesa_turn ? mesa_path : candela_path, threads);
      if (!result) return std::nullopt;
      (mesa_turn ? mesa_rates : candela_rates).push_back(result->work / result->seconds);
      (mesa_turn ? mesa_last : candela_last) = *result;
    }
  }
  Summary summary{workload,
                  threads,
                  mesa_last.unit + "/s",
                  median(mesa_rates),
                  median(candela_rates),
                  max_block_diff(mesa_last.grid, candela_last.grid)};
  return summary;
}

void print_summary_json(const Summary& s) {
  const std::string bench = "gl_compare/" + s.workload + "/threads:" + std::to_string(s.threads);
  candela::bench::print_json_line(bench, "mesa", s.unit, s.mesa_rate, s.unit);
  candela::bench::print_json_line(bench, "candela", s.unit, s.candela_rate, s.unit);
  candela::bench::print_json_line(bench, "candela/mesa", "speedup", s.candela_rate / s.mesa_rate,
                                  "x");
  candela::bench::print_json_line(bench, "candela/mesa", "image_max_block_diff", s.image_diff,
                                  "levels");
}

void print_table(const std::vector<Summary>& rows, const Options& options) {
  std::fprintf(stderr, "\nmedians of %d alternating runs per implementation\n", options.runs);
  std::fprintf(stderr, "%-16s %3s %-12s %12s %12s %8s %6s\n", "workload", "thr", "unit", "mesa",
               "candela", "speedup", "imgdiff");
  for (const Summary& s : rows) {
    std::fprintf(stderr, "%-16s %3d %-12s %12.4g %12.4g %8.3f %6.0f%s\n", s.workload.c_str(),
                 s.threads, s.unit.c_str(), s.mesa_rate, s.candela_rate,
                 s.candela_rate / s.mesa_rate, s.image_diff,
                 s.image_diff > options.tolerance ? "  IMAGE MISMATCH" : "");
  }
}

std::vector<int> parse_thread_list(const std::string& text) {
  std::vector<int> threads;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    int value = std::atoi(item.c_str());
    if (value > 0) threads.push_back(value);
  }
  return threads;
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (i + 1 >= argc) return std::nullopt;
    std::string value = argv[++i];
    if (arg == "--runs") {
      options.runs = std::max(1, std::atoi(value.c_str()));
    } else if (arg == "--threads") {
      options.threads = parse_thread_list(value);
    } else if (arg == "--workload") {
      options.only_workload = value;
    } else if (arg == "--tolerance") {
      options.tolerance = std::atof(value.c_str());
    } else if (arg == "--bin-dir") {
      options.bin_dir = value;
    } else {
      return std::nullopt;
    }
  }
  if (options.threads.empty()) return std::nullopt;
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  auto options = parse_options(argc, argv);
  if (!options) {
    std::fprintf(stderr,
                 "usage: gl_compare_driver [--runs N] [--threads 1,2] [--workload NAME] "
                 "[--tolerance LEVELS] [--bin-dir DIR]\n");
    return 2;
  }
  std::vector<Summary> rows;
  bool ok = true;
  for (const std::string& workload : kWorkloads) {
    if (!options->only_workload.empty() && workload != options->only_workload) continue;
    for (int threads : options->threads) {
      auto summary = compare_workload(*options, workload, threads);
      if (!summary) {
        ok = false;
        continue;
      }
      print_summary_json(*summary);
      if (summary->image_diff > options->tolerance) {
        std::fprintf(stderr, "gl_compare: IMAGE MISMATCH in %s (threads %d): %g > %g levels\n",
                     workload.c_str(), threads, summary->image_diff, options->tolerance);
        ok = false;
      }
      rows.push_back(*summary);
    }
  }
  print_table(rows, *options);
  return ok ? 0 : 1;
}
