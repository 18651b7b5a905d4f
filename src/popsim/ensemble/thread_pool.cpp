#include "popsim/ensemble/thread_pool.hpp"

#include <algorithm>
#include <exception>
#include <mutex>

#ifdef POPSIM_STD_THREADS
#include <thread>
#include <vector>
#else
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>
#endif

namespace popsim {

#ifdef POPSIM_STD_THREADS

namespace {

// `calls` of job(k), k = 0 .. calls - 1, each on its own thread; the first exception rethrown.
void on_threads(int calls, const std::function<void(int)>& job) {
  std::mutex mutex;
  std::exception_ptr first;
  std::vector<std::thread> threads;
  for (int k = 0; k < calls; ++k)
    threads.emplace_back([&, k] {
      try {
        job(k);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first) first = std::current_exception();
      }
    });
  for (std::thread& t : threads) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace

void run_workers(int threads, const std::function<void()>& worker) {
  on_threads(threads, [&](int) { worker(); });
}

void parallel_ranges(std::size_t count, int threads,
                     const std::function<void(std::size_t, std::size_t)>& body) {
  const auto chunks = static_cast<std::size_t>(std::max(1, threads));
  const std::size_t size = (count + chunks - 1) / chunks;
  on_threads(static_cast<int>(chunks), [&](int k) {
    const std::size_t begin = std::min(count, static_cast<std::size_t>(k) * size);
    const std::size_t end = std::min(count, begin + size);
    if (begin < end) body(begin, end);
  });
}

#else

void run_workers(int threads, const std::function<void()>& worker) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::task_group group;
    for (int k = 0; k < threads; ++k) group.run(worker);
    group.wait();  // rethrows the first exception
  });
}

void parallel_ranges(std::size_t count, int threads,
                     const std::function<void(std::size_t, std::size_t)>& body) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
  });
}

#endif

}  // namespace popsim
