// A small pool of std::jthread workers for data-parallel loops (tiles of the
// rasterizer, rows of the ray tracer). Work items are independent and
// claimed dynamically, so results never depend on the number of threads as
// long as each item writes only its own output.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace candela {

// CANDELA_THREADS if set to a positive integer, else all hardware threads
// (DESIGN.md, "Threads").
int default_thread_count();

class ThreadPool {
 public:
  // `thread_count` counts the calling thread, which works too: a pool of 1
  // runs everything inline.
  explicit ThreadPool(int thread_count = default_thread_count());
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int thread_count() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls body(i) for every i in [0, count), spread over the threads, and
  // returns when all calls have finished. The first exception thrown by a
  // body is rethrown here. Not reentrant: a body must not call parallel_for
  // on the same pool.
  void parallel_for(int64_t count, const std::function<void(int64_t)>& body);

 private:
  void worker_loop(const std::stop_token& stop);
  void run_items();

  std::vector<std::jthread> workers_;
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable done_;
  uint64_t generation_ = 0;
  int busy_workers_ = 0;
  const std::function<void(int64_t)>* body_ = nullptr;
  int64_t count_ = 0;
  std::atomic<int64_t> next_{0};
  std::exception_ptr first_error_;
};

}  // namespace candela
