// A progress reporter for long renders: a bar on stderr (label, bar,
// percentage, elapsed time and the estimated time left), drawn only when
// stderr is a terminal and the work has run for over a second (DESIGN.md,
// "Command line"). Thread-safe: workers call advance() concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace candela {

class Progress {
 public:
  Progress(std::string label, int64_t total, bool enabled = stderr_is_terminal());
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(int64_t amount = 1);
  // Clears the bar; called by the destructor if not before.
  void finish();

  double elapsed_seconds() const;
  int64_t done() const { return done_.load(std::memory_order_relaxed); }

  static bool stderr_is_terminal();

 private:
  void draw(int64_t done_now);

  std::string label_;
  int64_t total_;
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
  std::atomic<int64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex draw_mutex_;
};

}  // namespace candela
