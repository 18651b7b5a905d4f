#include "popsim/ensemble/memory_estimate.hpp"

#include <algorithm>

#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {

BatchMemory batch_memory(const std::vector<AgentRun>& runs, const std::vector<int>& replicates,
                         int threads) {
  BatchMemory memory;
  SimulationMemory largest;
  long total = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Problem& problem = runs[k].problem;
    const SimulationMemory one = simulation_memory(problem, runs[k].agents);
    memory.store += static_cast<double>(
        ReplicateStore::bytes_needed(replicates[k], one.rows, problem.strategies()));
    if (one.total() > largest.total()) largest = one;
    total += replicates[k];
  }
  const double at_once = static_cast<double>(std::min<long>(threads, total));
  memory.simulations = at_once * largest.total();
  memory.transit = at_once * largest.transit;
  return memory;
}

}  // namespace popsim
