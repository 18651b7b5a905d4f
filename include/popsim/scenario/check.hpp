// Checking a scenario: every rule, whether the scenario was read from a file or built in code.
// The result is a list of violations, each a key path and a message; a scenario read from a file
// turns the first into an error naming the file, line and key.
//
// A command checks what it uses: the problem (game, protocol, delays, initial state, rate
// policy, time grid) always, and the settings of the engines it runs. `popsim check` checks
// everything, so that a scenario it accepts runs with every command.
#pragma once

#include "popsim/core/error.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

enum class Uses : unsigned {
  kProblem = 0,     // the problem alone
  kMeanfield = 1,   // [meanfield]
  kAgents = 2,      // [agents]
  kEnsemble = 4,    // [ensemble]
  kValidation = 8,  // [validate]
  kEverything = 15,
};
constexpr Uses operator|(Uses a, Uses b) {
  return static_cast<Uses>(static_cast<unsigned>(a) | static_cast<unsigned>(b));
}
constexpr bool includes(Uses set, Uses part) {
  return (static_cast<unsigned>(set) & static_cast<unsigned>(part)) == static_cast<unsigned>(part);
}

// What a command that runs `uses` must refuse, in the order a user should fix it.
Violations check_scenario(const Scenario& scenario, Uses uses = Uses::kEverything,
                          const ScenarioLimits& limits = {});

// check_scenario, throwing InputError for the first violation, located by scenario.origin.
void require_valid(const Scenario& scenario, Uses uses = Uses::kEverything,
                   const ScenarioLimits& limits = {});

// The parts of the scenario `popsim run` runs: the mean field always, the ensemble and the
// validation when the scenario has their sections.
Uses uses_of_run(const Scenario& scenario);

}  // namespace popsim
