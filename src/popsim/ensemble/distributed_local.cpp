#include <atomic>
#include <mutex>

#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/thread_pool.hpp"

namespace popsim {

void run_local_tasks(const TaskSource& next, int threads, const TaskRunner& run,
                     const RecordSink& sink) {
  std::atomic<bool> failed{false};  // once one task throws, the others stop taking more
  run_workers(threads, [&] {
    ReplicateTask task;
    try {
      while (!failed.load(std::memory_order_relaxed) && next(task)) sink(run(task));
    } catch (...) {
      failed.store(true, std::memory_order_relaxed);
      throw;
    }
  });
}

void run_task_list(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink) {
  std::mutex mutex;
  std::size_t next_index = 0;
  run_local_tasks(
      [&](ReplicateTask& task) {
        const std::lock_guard lock(mutex);
        if (next_index == tasks.size()) return false;
        task = tasks[next_index++];
        return true;
      },
      threads, run, sink);
}

}  // namespace popsim
