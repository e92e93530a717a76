#include "core/thread_pool.hpp"

#include <cstdlib>
#include <string>

namespace candela {

int default_thread_count() {
  if (const char* env = std::getenv("CANDELA_THREADS")) {
    char* end = nullptr;
    long value = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && value > 0 && value <= 1024) return static_cast<int>(value);
  }
  unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

ThreadPool::ThreadPool(int thread_count) {
  int extra = thread_count > 1 ? thread_count - 1 : 0;
  workers_.reserve(static_cast<size_t>(extra));
  for (int i = 0; i < extra; ++i)
    workers_.emplace_back([this](const std::stop_token& stop) { worker_loop(stop); });
}

ThreadPool::~ThreadPool() {
  for (auto& worker : workers_) worker.request_stop();
  wake_.notify_all();
  // Join here, not in the members' destructors: workers_ is declared before
  // the mutex and condition variables, so it would be destroyed after them
  // while a worker could still be inside wake_.wait().
  for (auto& worker : workers_) worker.join();
}

void ThreadPool::run_items() {
  for (;;) {
    int64_t i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= count_) return;
    try {
      (*body_)(i);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!first_error_) first_error_ = std::current_exception();
      next_.store(count_, std::memory_order_relaxed);  // stop handing out items
    }
  }
}

void ThreadPool::worker_loop(const std::stop_token& stop) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (!wake_.wait(lock, stop, [&] { return generation_ != seen; })) return;
      seen = generation_;
      ++busy_workers_;
    }
    run_items();
    {
      std::lock_guard lock(mutex_);
      --busy_workers_;
    }
    done_.notify_all();
  }
}

void ThreadPool::parallel_for(int64_t count, const std::function<void(int64_t)>& body) {
  if (count <= 0) return;
  if (workers_.empty() || count == 1) {
    for (int64_t i = 0; i < count; ++i) body(i);
    return;
  }
  {
    std::unique_lock lock(mutex_);
    // A worker woken late by the previous loop may still be leaving it; let
    // it go before the job's fields change under it.
    done_.wait(lock, [&] { return busy_workers_ == 0; });
    body_ = &body;
    count_ = count;
    next_.store(0, std::memory_order_relaxed);
    first_error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  run_items();
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    // Every item has been claimed once run_items returns here; wait for the
    // workers still finishing theirs.
    done_.wait(lock, [&] { return busy_workers_ == 0; });
    body_ = nullptr;
    error = first_error_;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace candela
