#include <cmath>

#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"

namespace popsim {

AgentEnsembles run_agent_ensembles(const std::vector<Scenario>& scenarios,
                                   const std::vector<int>& replicates, int threads,
                                   Progress* progress) {
  std::vector<EnsembleRequest> requests;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    check_agent_inputs(scenarios[k]);
    requests.push_back({replicates[k], scenarios[k].agents.seed});
  }
  std::atomic<std::uint64_t> events{0};
  auto stores = run_ensembles(
      requests, threads,
      [&](int ensemble, int /*replicate*/, Engine& engine) {
        SimulationResult result =
            simulate_agents(scenarios[static_cast<std::size_t>(ensemble)], engine);
        if (result.interrupted) throw Interrupted();
        events.fetch_add(result.events, std::memory_order_relaxed);
        return std::move(result.path);
      },
      progress);
  return {std::move(stores), events.load()};
}

std::size_t agent_ensembles_bytes(const std::vector<Scenario>& scenarios,
                                  const std::vector<int>& replicates) {
  std::size_t total = 0;
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const TimeSpec& time = scenarios[k].time;
    // The output grid t = k * output_step, k = 0 .. floor(horizon / output_step).
    const auto rows = static_cast<Index>(std::floor(time.horizon / time.output_step + 1e-9)) + 1;
    total += ReplicateStore::bytes_needed(replicates[k], rows, scenarios[k].strategies());
  }
  return total;
}

}  // namespace popsim
