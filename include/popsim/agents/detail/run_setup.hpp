// What every agent simulator does before its first event: the checks of the method that runs
// (whatever agents.method says), the rate policy and the initial counts.
#pragma once

#include "popsim/agents/simulate.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim::agents_detail {

struct RunSetup {
  RatePolicy policy;
  CountVector initial;
};

// Throws InputError for what check_agent_inputs reports with agents.method = `method`.
RunSetup set_up_run(const Problem& problem, const AgentSpec& agents, AgentMethod method);

}  // namespace popsim::agents_detail
