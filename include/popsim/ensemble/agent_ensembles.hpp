// Ensembles of agent simulations: what `popsim ensemble`, `popsim validate` and tune-bench run.
// Each run is one ensemble (a sweep point, a population size) with its own agents.seed and
// agents.method; all of them share one pool of `threads` threads.
#pragma once

#include <cstdint>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/ensemble/ensemble.hpp"

namespace popsim {

struct AgentEnsembles {
  std::vector<ReplicateStore> stores;  // one per scenario (complete on rank 0 only)
  std::uint64_t events = 0;            // switches + arrivals, over every replicate
};

// Throws InputError when a run cannot be simulated (check_agent_inputs): what
// run_agent_ensembles checks first, for callers that must know before they create anything (a
// checkpoint).
void check_agent_ensembles(const std::vector<AgentRun>& runs);

// Checks every run first (InputError before anything runs), then runs replicates[k]
// replicates of runs[k], replicate r drawing from stream(runs[k].agents.seed, r).
// A stop request (SIGINT) throws Interrupted.
AgentEnsembles run_agent_ensembles(const std::vector<AgentRun>& runs,
                                   const std::vector<int>& replicates, int threads,
                                   Progress* progress = nullptr);
// The same with finished replicates to keep and a callback per new one (checkpoints).
AgentEnsembles run_agent_ensembles(const std::vector<AgentRun>& runs,
                                   const std::vector<int>& replicates, int threads,
                                   BatchOptions options);

// Bytes the stores of these ensembles will hold (ReplicateStore::bytes_needed on the output
// grid of each run).
std::size_t agent_ensembles_bytes(const std::vector<AgentRun>& runs,
                                  const std::vector<int>& replicates);

}  // namespace popsim
