// The build without MPI: one process, every task on its own oneTBB threads.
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

int value_of_output_rank(int value) {
  return value;
}

void execute_tasks(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink) {
  run_task_list(tasks, threads, run, sink);
}

}  // namespace popsim
