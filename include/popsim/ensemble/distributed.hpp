// Where the replicates of a batch run: on this process's oneTBB threads, or, in a build with
// POPSIM_MPI, on every rank of MPI_COMM_WORLD. One small interface with two implementations
// chosen by CMake (distributed_serial.cpp, distributed_mpi.cpp), so the
// engine and the commands do not know which one they got.
//
// Balancing is dynamic in both: idle threads (and idle ranks, which ask rank 0 for a few
// tasks at a time) take the next task in list order. Which thread or rank runs a task does not
// matter for the results: a task's randomness is stream(seed, replicate) and results are
// stored by index.
#pragma once

#include <functional>
#include <vector>

#include "popsim/ensemble/replicate_record.hpp"

namespace popsim {

struct ReplicateTask {
  int ensemble = 0;
  int replicate = 0;
};

// Runs one task; called concurrently from worker threads of any rank.
using TaskRunner = std::function<ReplicateRecord(const ReplicateTask&)>;
// Receives every finished replicate, on rank 0 only; called concurrently from several
// threads (must be thread-safe).
using RecordSink = std::function<void(ReplicateRecord&&)>;

// The process-wide MPI lifetime, owned by main: initializes MPI (MPI_THREAD_FUNNELED: only
// the main thread of a rank talks to other ranks) when the build has MPI and the process was
// started by mpirun or srun, and does nothing otherwise, so a plain `popsim ...` never touches
// MPI. Under a launcher it opens the MPI module first (mpi_calls.hpp in src/popsim/ensemble/) and
// throws RuntimeFailure, naming the paths tried, when it cannot.
class DistributedSession {
 public:
  DistributedSession(int& argc, char**& argv);
  DistributedSession(const DistributedSession&) = delete;
  DistributedSession& operator=(const DistributedSession&) = delete;
  // Ends MPI and returns the exit status: MPI_Finalize when no rank can be left waiting for
  // this one, MPI_Abort(status) when it leaves mid-exchange or fails before one (so that the
  // job stops instead of hanging).
  int finish(int status);
};

// Rank of this process and number of processes (0 and 1 without MPI, or when not started by
// mpirun). Only rank 0 reads checkpoints and writes outputs.
int process_rank();
int process_count();
inline bool is_output_rank() {
  return process_rank() == 0;
}

// Rank 0's `value`, on every rank: each rank calls it at the same point (MPI_Bcast); in one
// process, `value` itself. For what only rank 0 knows and every rank must act on alike (whether
// a part of `popsim run` is to run, the exit status of a part only rank 0 ran).
int value_of_output_rank(int value);

// Runs every task in `tasks` once (rank 0's list; other ranks pass the same list and receive
// tasks from rank 0) on `threads` threads per rank, and hands each result to `sink` on rank 0.
// The first exception (including Interrupted) stops the handing out of tasks and is rethrown
// once the running ones end; under MPI a failure on any rank aborts the job (see the MPI file).
void execute_tasks(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink);

// The in-process part both implementations share: `threads` loops that each take the next
// task from `next()` (false: none left) until there are none, on one oneTBB arena.
using TaskSource = std::function<bool(ReplicateTask&)>;
void run_local_tasks(const TaskSource& next, int threads, const TaskRunner& run,
                     const RecordSink& sink);
// run_local_tasks over a fixed list, taken in list order: execute_tasks in one process.
void run_task_list(const std::vector<ReplicateTask>& tasks, int threads, const TaskRunner& run,
                   const RecordSink& sink);

}  // namespace popsim
