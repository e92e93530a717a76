#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace candela {

namespace {
constexpr auto kFirstDrawDelay = std::chrono::seconds(1);
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
constexpr int kBarWidth = 40;
}  // namespace

bool Progress::stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

Progress::Progress(std::string label, int64_t total, bool enabled)
    : label_(std::move(label)),
      total_(std::max<int64_t>(total, 1)),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  finish();
}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::advance(int64_t amount) {
  int64_t done_now = done_.fetch_add(amount, std::memory_order_relaxed) + amount;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  if (now - start_ < kFirstDrawDelay || now - last_draw_ < kRedrawInterval) return;
  std::unique_lock lock(draw_mutex_, std::try_to_lock);
  if (!lock || finished_) return;
  last_draw_ = now;
  draw(done_now);
}

void Progress::draw(int64_t done_now) {
  double fraction =
      std::clamp(static_cast<double>(done_now) / static_cast<double>(total_), 0.0, 1.0);
  int filled = static_cast<int>(fraction * kBarWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.resize(kBarWidth, '.');
  // ETA by the rate so far: elapsed · (1 − f) / f.
  const double elapsed = elapsed_seconds();
  const std::string eta =
      fraction > 0.0
          ? "ETA " + std::to_string(std::lround(elapsed * (1.0 - fraction) / fraction)) + "s"
          : "ETA ?";
  std::fprintf(stderr, "\r%s [%s] %3d%% %.1fs %s\033[K", label_.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100.0), elapsed, eta.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  std::lock_guard lock(draw_mutex_);
  if (finished_) return;
  finished_ = true;
  if (drawn_) {
    std::fprintf(stderr, "\r\033[K");  // erase the bar's line
    std::fflush(stderr);
  }
}

}  // namespace candela
