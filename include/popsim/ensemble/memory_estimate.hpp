// The memory a batch of agent ensembles will hold at its peak (per process; under MPI, rank 0's,
// which stores every path): each ensemble's replicate store, plus the simulations running at
// once on the threads.
#pragma once

#include <vector>

#include "popsim/agents/memory_estimate.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"

namespace popsim {

struct BatchMemory {
  double store = 0.0;        // the replicates' paths kept for the statistics
  double simulations = 0.0;  // min(threads, replicates) runs of the largest ensemble at once
  double transit = 0.0;      // of which the agents in transit (or tau-leap buckets)
  double total() const { return store + simulations; }
};

BatchMemory batch_memory(const std::vector<AgentRun>& runs, const std::vector<int>& replicates,
                         int threads);

}  // namespace popsim
