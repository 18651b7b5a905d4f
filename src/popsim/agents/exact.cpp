#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"

namespace popsim {

SimulationResult simulate_exact(const Scenario& scenario, Engine& engine,
                                const SimulationOptions& options) {
  check_simulation_inputs(scenario);
  RatePolicy policy = make_rate_policy(scenario);
  const CountVector initial = initial_counts(scenario.x0, scenario.agents.N);
  return with_exact_engine(scenario, initial, policy.lambda(), engine, [&](auto& simulator) {
    return run_on_grid(simulator, scenario, policy, options);
  });
}

}  // namespace popsim
