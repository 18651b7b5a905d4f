// The Monte Carlo engine, independent of what a replicate simulates: runs replicates of one or
// more ensembles (sweep points, validation sizes) on one oneTBB pool and stores each path by
// its index.
//
// Randomness is data: replicate r of every ensemble draws from stream(seed, r), created before
// the replicate runs and owned by it, so the paths, and everything reduced from them in index
// order, are the same bytes for any thread count and any schedule. Ensembles that share a seed
// therefore share their random streams (common random numbers across sweep points).
#pragma once

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "popsim/core/interrupt.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/ensemble/progress.hpp"
#include "popsim/ensemble/replicate_store.hpp"
#include "popsim/random/rng.hpp"

namespace popsim {

// All cores the process may use (tbb's default concurrency).
int default_threads();

// Throws InputError (naming `option`) unless 1 <= value; threads also at most 1024.
void check_replicates(int replicates, const char* option);
void check_threads(int threads, const char* option);

// One ensemble of a batch: how many replicates, and the master seed of their streams.
struct EnsembleRequest {
  int replicates = 1;
  std::uint64_t seed = 1;
};

// Runs, for every ensemble e and replicate r < requests[e].replicates, run_one(e, r, engine)
// with engine = stream(requests[e].seed, r), on `threads` threads; returns one complete store
// per ensemble. run_one: (int ensemble, int replicate, Engine&) -> Trajectory. Every
// (ensemble, replicate) pair is one task (grainsize 1): replicates differ in cost, and the pool
// balances them. An exception from run_one cancels the rest and is rethrown here; so does a
// stop request (SIGINT), checked before every replicate: Interrupted.
template <class Replicate>
std::vector<ReplicateStore> run_ensembles(const std::vector<EnsembleRequest>& requests, int threads,
                                          Replicate&& run_one, Progress* progress = nullptr) {
  std::vector<ReplicateStore> stores;
  std::vector<std::size_t> first_task{0};  // task index of each ensemble's replicate 0
  for (const EnsembleRequest& request : requests) {
    stores.emplace_back(request.replicates);
    first_task.push_back(first_task.back() + static_cast<std::size_t>(request.replicates));
  }
  const std::size_t tasks = first_task.back();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, tasks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t task = range.begin(); task != range.end(); ++task) {
            const auto next = std::upper_bound(first_task.begin(), first_task.end(), task);
            const auto e = static_cast<std::size_t>(next - first_task.begin() - 1);
            const auto replicate = static_cast<int>(task - first_task[e]);
            throw_if_stop_requested();
            Engine engine = stream(requests[e].seed, static_cast<std::uint64_t>(replicate));
            stores[e].put(replicate, run_one(static_cast<int>(e), replicate, engine));
            if (progress) progress->advance();
          }
        },
        tbb::simple_partitioner());
  });
  return stores;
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
