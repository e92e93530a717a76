// DESIGN.md's benchmark output: one JSON object per line,
//   {"bench": …, "impl": …, "metric": …, "value": …, "unit": …}
// so runs can be compared by script. Hand-timed benchmarks call
// print_json_line; Google Benchmark ones run with JsonLinesReporter, which
// prints each benchmark's time and counters (the median when repeated).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace candela::bench {

inline void print_json_line(const std::string& bench, const std::string& impl,
                            const std::string& metric, double value, const std::string& unit) {
  std::printf(R"({"bench": "%s", "impl": "%s", "metric": "%s", "value": %.6g, "unit": "%s"})"
              "\n",
              bench.c_str(), impl.c_str(), metric.c_str(), value, unit.c_str());
  std::fflush(stdout);
}

class JsonLinesReporter : public benchmark::BenchmarkReporter {
 public:
  explicit JsonLinesReporter(std::string impl) : impl_(std::move(impl)) {}

  bool ReportContext(const Context&) override { return true; }

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      // Repeated runs: report the median only; single runs: the run itself.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median") continue;
      if (run.run_type == Run::RT_Iteration && run.repetitions > 1) continue;
      const std::string name = run.run_name.str();
      print_json_line(name, impl_, "real_time", run.GetAdjustedRealTime(),
                      benchmark::GetTimeUnitString(run.time_unit));
      for (const auto& [counter, value] : run.counters) {
        bool rate = (value.flags & benchmark::Counter::kIsRate) != 0;
        bool named_as_rate = counter.size() > 2 && counter.ends_with("/s");
        print_json_line(name, impl_, counter, value.value,
                        rate && !named_as_rate ? counter + "/s" : counter);
      }
    }
  }

 private:
  std::string impl_;
};

// main() for Google Benchmark executables that report as JSON lines.
inline int run_benchmarks_as_json_lines(int argc, char** argv, const std::string& impl) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  JsonLinesReporter reporter(impl);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace candela::bench
