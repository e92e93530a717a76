#include "core/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <numeric>
#include <stdexcept>

#include "core/progress.hpp"

namespace candela {
namespace {

TEST(ThreadPool, EveryItemRunsExactlyOnce) {
  for (int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.thread_count(), threads);
    for (int round = 0; round < 50; ++round) {
      std::vector<int> hits(1000, 0);
      pool.parallel_for(static_cast<int64_t>(hits.size()),
                        [&](int64_t i) { ++hits[static_cast<size_t>(i)]; });
      for (int h : hits) ASSERT_EQ(h, 1);
    }
  }
}

TEST(ThreadPool, ResultIndependentOfThreadCount) {
  auto run = [](int threads) {
    ThreadPool pool(threads);
    std::vector<double> out(257);
    pool.parallel_for(257, [&](int64_t i) {
      out[static_cast<size_t>(i)] = std::sqrt(static_cast<double>(i)) * 3.0;
    });
    return out;
  };
  EXPECT_EQ(run(1), run(4));
}

TEST(ThreadPool, RethrowsFirstExceptionAndStaysUsable) {
  ThreadPool pool(3);
  EXPECT_THROW(pool.parallel_for(100,
                                 [](int64_t i) {
                                   if (i == 42) throw std::runtime_error("boom");
                                 }),
               std::runtime_error);
  int64_t sum = 0;
  std::mutex mutex;
  pool.parallel_for(10, [&](int64_t i) {
    std::lock_guard lock(mutex);
    sum += i;
  });
  EXPECT_EQ(sum, 45);
  pool.parallel_for(0, [](int64_t) { FAIL(); });
}

TEST(ThreadPool, DefaultThreadCountReadsEnvironment) {
  ::setenv("CANDELA_THREADS", "3", 1);
  EXPECT_EQ(default_thread_count(), 3);
  ::setenv("CANDELA_THREADS", "zero", 1);
  EXPECT_GE(default_thread_count(), 1);
  ::setenv("CANDELA_THREADS", "-4", 1);
  EXPECT_GE(default_thread_count(), 1);
  ::unsetenv("CANDELA_THREADS");
  EXPECT_GE(default_thread_count(), 1);
}

// Workers still waiting for their first job when the pool goes away must be
// joined before the condition variables they wait on are destroyed (the
// sanitizer build reports a use-after-free otherwise).
TEST(ThreadPool, DestroyingRightAfterCreationOrUseIsSafe) {
  for (int round = 0; round < 2000; ++round) {
    ThreadPool idle(3);
    ThreadPool used(3);
    std::atomic<int> sum{0};
    used.parallel_for(8, [&](int64_t i) { sum += static_cast<int>(i); });
    EXPECT_EQ(sum.load(), 28);
  }
}

TEST(Progress, CountsFromManyThreads) {
  Progress progress("test", 1000, /*enabled=*/false);
  ThreadPool pool(4);
  pool.parallel_for(1000, [&](int64_t) { progress.advance(); });
  EXPECT_EQ(progress.done(), 1000);
  progress.finish();
  progress.finish();  // idempotent
  EXPECT_GE(progress.elapsed_seconds(), 0.0);
}

}  // namespace
}  // namespace candela
