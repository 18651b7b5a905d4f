// The parallel loops' threads (oneTBB, or std::threads in a ThreadSanitizer build): every worker
// runs, every index is covered once, the first exception reaches the caller.
#include "popsim/ensemble/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace popsim {
namespace {

TEST(ThreadPool, RunsEveryWorker) {
  for (int threads : {1, 2}) {
    std::atomic<int> calls{0};
    run_workers(threads, [&] { calls.fetch_add(1); });
    EXPECT_EQ(calls.load(), threads);
  }
}

TEST(ThreadPool, RethrowsAWorkersException) {
  std::atomic<int> calls{0};
  EXPECT_THROW(run_workers(2,
                           [&] {
                             if (calls.fetch_add(1) == 0) throw std::runtime_error("first");
                           }),
               std::runtime_error);
  EXPECT_GE(calls.load(), 1);  // oneTBB may skip a worker that had not started
}

TEST(ThreadPool, RangesCoverEveryIndexOnce) {
  for (std::size_t count : {0, 1, 2, 7, 1000}) {
    for (int threads : {1, 2}) {
      std::vector<int> seen(count, 0);
      std::mutex mutex;
      parallel_ranges(count, threads, [&](std::size_t begin, std::size_t end) {
        ASSERT_LT(begin, end);
        const std::lock_guard lock(mutex);
        for (std::size_t k = begin; k < end; ++k) ++seen[k];
      });
      EXPECT_EQ(seen, std::vector<int>(count, 1)) << count << " on " << threads;
    }
  }
}

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define POPSIM_UNDER_TSAN 1
#endif
#endif

#ifdef POPSIM_UNDER_TSAN
// tools/test-tsan's premise: a race between two workers is reported (the pool does not hide its
// threads' hand-offs from TSan, as oneTBB's uninstrumented library would in both directions).
TEST(ThreadPool, ThreadSanitizerSeesARaceBetweenWorkers) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        long unguarded = 0;
        run_workers(2, [&] {
          for (int k = 0; k < 1000; ++k) unguarded = unguarded + 1;
        });
        std::printf("%ld\n", unguarded);
      },
      "ThreadSanitizer: data race");
}
#endif

}  // namespace
}  // namespace popsim
