// What every agent simulator does before its first event: the checks of the method that runs
// (whatever agents.method says), the rate control and the initial counts.
#pragma once

#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/rate_control.hpp"

namespace popsim::agents_detail {

struct RunSetup {
  RateControl rates;
  CountVector initial;     // in the game
  CountVector in_transit;  // at t = 0, to each strategy (initial.y)
};

// Throws InputError for what check_agent_inputs reports with agents.method = `method`.
RunSetup set_up_run(const Problem& problem, const AgentSpec& agents, AgentMethod method);

// The populations' initial lambdas, for the engines.
std::vector<double> initial_lambdas(const RateControl& rates);

}  // namespace popsim::agents_detail
