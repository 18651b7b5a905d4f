// Ensembles of the exact agent simulator: what `popsim ensemble`, `popsim validate` and the
// scaling benchmark run. Each scenario is one ensemble (a sweep point, a population size) with
// its own agents.seed; all of them share one pool of `threads` threads.
#pragma once

#include <cstdint>
#include <vector>

#include "popsim/ensemble/ensemble.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

struct AgentEnsembles {
  std::vector<ReplicateStore> stores;  // one per scenario (complete on rank 0 only)
  std::uint64_t events = 0;            // switches + arrivals, over every replicate
};

// Throws InputError when a scenario cannot be simulated: what run_agent_ensembles checks
// first, for callers that must know before they create anything (a checkpoint).
void check_agent_ensembles(const std::vector<Scenario>& scenarios);

// Checks every scenario first (InputError before anything runs), then runs replicates[k]
// replicates of scenarios[k], replicate r drawing from stream(scenarios[k].agents.seed, r).
// A stop request (SIGINT) throws Interrupted.
AgentEnsembles run_agent_ensembles(const std::vector<Scenario>& scenarios,
                                   const std::vector<int>& replicates, int threads,
                                   Progress* progress = nullptr);
// The same with finished replicates to keep and a callback per new one (checkpoints).
AgentEnsembles run_agent_ensembles(const std::vector<Scenario>& scenarios,
                                   const std::vector<int>& replicates, int threads,
                                   BatchOptions options);

// Bytes the stores of these ensembles will hold (ReplicateStore::bytes_needed on the output
// grid of each scenario).
std::size_t agent_ensembles_bytes(const std::vector<Scenario>& scenarios,
                                  const std::vector<int>& replicates);

}  // namespace popsim
