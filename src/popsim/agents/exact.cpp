#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/detail/initial_transit.hpp"
#include "popsim/agents/detail/run_setup.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {

SimulationResult simulate_exact(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                const SimulationOptions& options) {
  agents_detail::RunSetup run = agents_detail::set_up_run(problem, agents, AgentMethod::kExact);
  const Count population = run.initial.sum() + run.in_transit.sum();
  return with_exact_engine(problem, run.initial, population,
                           agents_detail::initial_lambdas(run.rates), engine, [&](auto& simulator) {
                             agents_detail::start_in_transit(simulator, flat_delays(problem),
                                                             run.in_transit,
                                                             flat_initial_arrival(problem), engine);
                             return run_on_grid(simulator, problem, agents, run.rates, options);
                           });
}

}  // namespace popsim
