#include "popsim/agents/detail/run_setup.hpp"

#include <utility>

namespace popsim::agents_detail {

RunSetup set_up_run(const Problem& problem, const AgentSpec& agents, AgentMethod method) {
  AgentSpec checked = agents;
  checked.method = method;
  check_agent_inputs(problem, checked);
  InitialCounts counts = initial_agent_counts(problem, agents.N);
  return {RateControl(problem), std::move(counts.in_game), std::move(counts.in_transit)};
}

std::vector<double> initial_lambdas(const RateControl& rates) {
  std::vector<double> lambda;
  for (int q = 0; q < rates.populations(); ++q) lambda.push_back(rates.lambda(q));
  return lambda;
}

}  // namespace popsim::agents_detail
