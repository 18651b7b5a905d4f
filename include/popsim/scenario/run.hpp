// Running a scenario with its own engine settings: the problem with its [meanfield] or [agents]
// section. The scenario should have passed check_scenario for what it runs (the engines repeat
// only their cheap checks).
#pragma once

#include "popsim/agents/simulate.hpp"
#include "popsim/core/random.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

inline MeanfieldResult solve_meanfield(const Scenario& scenario) {
  return solve_meanfield(scenario, scenario.meanfield);
}

inline SimulationResult simulate_agents(const Scenario& scenario, Engine& engine,
                                        const SimulationOptions& options = {}) {
  return simulate_agents(scenario, scenario.agents, engine, options);
}

}  // namespace popsim
