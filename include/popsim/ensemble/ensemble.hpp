// The Monte Carlo engine, independent of what a replicate simulates: runs replicates of one or
// more ensembles (sweep points, validation sizes) on one oneTBB pool (and, under MPI, on every
// rank: distributed.hpp) and stores each path by its index.
//
// Randomness is data: replicate r of every ensemble draws from stream(seed, r), created before
// the replicate runs and owned by it, so the paths, and everything reduced from them in index
// order, are the same bytes for any thread count, any schedule and any number of ranks.
// Ensembles that share a seed therefore share their random streams (common random numbers
// across sweep points). Replicates already finished (read from a checkpoint) are stored as
// they are and not run again, so a resumed batch gives the same bytes as an uninterrupted one.
#pragma once

// Replicates run inside a oneTBB arena: run_one may ask tbb::this_task_arena which thread it is.
#include <oneapi/tbb/task_arena.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

#include "popsim/core/interrupt.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/ensemble/distributed.hpp"
#include "popsim/ensemble/progress.hpp"
#include "popsim/ensemble/replicate_record.hpp"
#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {

// All cores the process may use (tbb's default concurrency).
int default_threads();

// Throws InputError (naming `option`) unless 1 <= value; threads also at most 1024.
void check_replicates(int replicates, const char* option);
void check_threads(int threads, const char* option);

// Threads as asked for and as run: oneTBB never runs more threads than the cores this process
// may use, so more are not promised (summary.json records both).
struct ThreadCount {
  int requested = 1;
  int used = 1;
};
// `requested` threads (checked as check_threads does, naming `option`) as run: at most
// default_threads().
ThreadCount threads_for(int requested, const char* option);

// One ensemble of a batch: how many replicates, and the master seed of their streams.
struct EnsembleRequest {
  int replicates = 1;
  std::uint64_t seed = 1;
};

// What a replicate may return instead of a bare Trajectory: the path and the simulator's
// event count.
struct ReplicateOutcome {
  Trajectory path;
  std::uint64_t events = 0;
};

struct BatchOptions {
  Progress* progress = nullptr;
  // Replicates finished earlier (a resumed checkpoint): stored, not run again.
  std::vector<ReplicateRecord> finished;
  // Called once for every replicate run now, as it finishes, from worker threads (rank 0
  // only under MPI): the checkpoint appends it here.
  std::function<void(const ReplicateRecord&)> on_finished;
};

struct BatchResult {
  std::vector<ReplicateStore> stores;  // complete on rank 0; empty stores on other ranks
  std::vector<std::uint64_t> events;   // per ensemble, over every replicate (finished ones too)
};

// The tasks of `requests` that `stores` do not hold yet, ensemble by ensemble in replicate
// order.
std::vector<ReplicateTask> missing_tasks(const std::vector<EnsembleRequest>& requests,
                                         const std::vector<ReplicateStore>& stores);

// Stores the finished records into fresh stores; a record outside the requests is a
// RuntimeFailure, a repeated one is ignored (it holds the same path).
BatchResult start_batch(const std::vector<EnsembleRequest>& requests,
                        const std::vector<ReplicateRecord>& finished);

// Runs, for every ensemble e and replicate r < requests[e].replicates not yet finished,
// run_one(e, r, engine) with engine = stream(requests[e].seed, r), on `threads` threads (per
// rank); run_one: (int ensemble, int replicate, Engine&) -> Trajectory or ReplicateOutcome.
// Every (ensemble, replicate) pair is one task: replicates differ in cost, and idle threads
// take the next one. An exception from run_one stops the batch and is rethrown here; so does
// a stop request (SIGINT), checked before every replicate: Interrupted.
template <class Replicate>
BatchResult run_batch(const std::vector<EnsembleRequest>& requests, int threads,
                      Replicate&& run_one, BatchOptions options = {}) {
  // The finished paths are copied into the stores; release the records right away rather than
  // hold every resumed path twice for the whole batch.
  const auto resumed = static_cast<long>(options.finished.size());
  BatchResult result = start_batch(requests, std::exchange(options.finished, {}));
  if (options.progress) options.progress->advance(resumed);
  std::mutex events_mutex;
  const TaskRunner runner = [&](const ReplicateTask& task) {
    throw_if_stop_requested();
    Engine engine = stream(requests[static_cast<std::size_t>(task.ensemble)].seed,
                           static_cast<std::uint64_t>(task.replicate));
    ReplicateRecord record{task.ensemble, task.replicate, 0, Trajectory{}};
    auto outcome = run_one(task.ensemble, task.replicate, engine);
    if constexpr (std::is_same_v<decltype(outcome), Trajectory>) {
      record.path = std::move(outcome);
    } else {
      record.path = std::move(outcome.path);
      record.events = outcome.events;
    }
    return record;
  };
  const RecordSink sink = [&](ReplicateRecord&& record) {
    const auto e = static_cast<std::size_t>(record.ensemble);
    result.stores[e].put(record.replicate, record.path);
    if (options.on_finished) options.on_finished(record);
    {
      const std::lock_guard lock(events_mutex);
      result.events[e] += record.events;
    }
    if (options.progress) options.progress->advance();
  };
  execute_tasks(missing_tasks(requests, result.stores), threads, runner, sink);
  return result;
}

// The same without checkpoint or event counts: one complete store per ensemble.
template <class Replicate>
std::vector<ReplicateStore> run_ensembles(const std::vector<EnsembleRequest>& requests, int threads,
                                          Replicate&& run_one, Progress* progress = nullptr) {
  BatchOptions options;
  options.progress = progress;
  return run_batch(requests, threads, std::forward<Replicate>(run_one), std::move(options)).stores;
}

// One ensemble: run_one(Engine&, int replicate) -> Trajectory.
template <class Replicate>
ReplicateStore run_ensemble(int replicates, int threads, std::uint64_t seed, Replicate&& run_one,
                            Progress* progress = nullptr) {
  auto stores = run_ensembles(
      {EnsembleRequest{replicates, seed}}, threads,
      [&](int /*ensemble*/, int replicate, Engine& engine) { return run_one(engine, replicate); },
      progress);
  return std::move(stores.front());
}

}  // namespace popsim
