#include "popsim/agents/detail/run_setup.hpp"

#include "popsim/analysis/rate_policy.hpp"

namespace popsim::agents_detail {

RunSetup set_up_run(const Problem& problem, const AgentSpec& agents, AgentMethod method) {
  AgentSpec checked = agents;
  checked.method = method;
  check_agent_inputs(problem, checked);
  return {make_rate_policy(problem), initial_counts(problem.x0, agents.N)};
}

}  // namespace popsim::agents_detail
