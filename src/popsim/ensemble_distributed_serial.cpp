// The build without MPI: one process, every task on its own oneTBB threads.
#include <mutex>

#include "popsim/ensemble/distributed.hpp"

namespace popsim {

DistributedSession::DistributedSession(int& /*argc*/, char**& /*argv*/) {}

int DistributedSession::finish(int status) {
  return status;
}

int process_rank() {
  return 0;
}

int process_count() {
  return 1;
}

void execute_tasks(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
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
