#include <cmath>

#include "popsim/agents/simulate.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"

namespace popsim {

void check_agent_ensembles(const std::vector<AgentRun>& runs) {
  for (const AgentRun& run : runs) check_agent_inputs(run.problem, run.agents);
}

AgentEnsembles run_agent_ensembles(const std::vector<AgentRun>& runs,
                                   const std::vector<int>& replicates, int threads,
                                   Progress* progress) {
  BatchOptions options;
  options.progress = progress;
  return run_agent_ensembles(runs, replicates, threads, std::move(options));
}

AgentEnsembles run_agent_ensembles(const std::vector<AgentRun>& runs,
                                   const std::vector<int>& replicates, int threads,
                                   BatchOptions options) {
  check_agent_ensembles(runs);
  std::vector<EnsembleRequest> requests;
  for (std::size_t k = 0; k < runs.size(); ++k)
    requests.push_back({replicates[k], runs[k].agents.seed});
  BatchResult batch = run_batch(
      requests, threads,
      [&](int ensemble, int /*replicate*/, Engine& engine) {
        const AgentRun& run = runs[static_cast<std::size_t>(ensemble)];
        SimulationResult result = simulate_agents(run.problem, run.agents, engine);
        if (result.interrupted) throw Interrupted();
        return ReplicateOutcome{std::move(result.path), result.events};
      },
      std::move(options));
  std::uint64_t events = 0;
  for (std::uint64_t e : batch.events) events += e;
  return {std::move(batch.stores), events};
}

std::size_t agent_ensembles_bytes(const std::vector<AgentRun>& runs,
                                  const std::vector<int>& replicates) {
  std::size_t total = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const TimeSpec& time = runs[k].problem.time;
    // The output grid t = k * output_step, k = 0 .. floor(horizon / output_step).
    const auto rows = static_cast<Index>(std::floor(time.horizon / time.output_step + 1e-9)) + 1;
    total += ReplicateStore::bytes_needed(replicates[k], rows, runs[k].problem.strategies());
  }
  return total;
}

}  // namespace popsim
