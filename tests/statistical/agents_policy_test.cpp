// Fig. 3 with N = 10^4 agents: Algorithm 1, observing the empirical in-game shares every
// control_step, lowers lambda, and the share of agents in transit falls below 1e-3 (fewer than
// 10 agents) and stays there, as in the mean field. Fixed seed. Tolerance: Algorithm 1 cuts
// lambda at t ~ 4 from 1 to ~2e-4 and the mean-field transit share settles at 3.7e-5 (0.4
// agents of 10^4); over t >= t_1 + d_max seeds 1..10 peak at 2e-4 to 4e-4, so 1e-3 has margin.
#include <gtest/gtest.h>

#include "../paper_scenarios.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {
namespace {

TEST(AgentsPolicy, Fig3LowersLambdaAndEmptiesTheTransit) {
  const Scenario s = testing::paper_fig3(10000, 30.0);
  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_exact(s, s.agents, rng);
  ASSERT_GE(result.lambda_updates.size(), 2u);
  EXPECT_EQ(result.lambda_updates.front().lambda, 1.0);
  // Algorithm 1 cannot act before t = 2 d_max = 4.
  EXPECT_GE(result.lambda_updates[1].t, 4.0);
  for (std::size_t k = 1; k < result.lambda_updates.size(); ++k)
    EXPECT_LT(result.lambda_updates[k].lambda, 1.0);
  const Index last = result.path.rows() - 1;
  EXPECT_LT(result.path.lambda(last), 1.0);
  // Agents that left before the first cut still arrive up to d_max later; from then on the
  // transit share stays below 1e-3 (at t = 0 it is 0 trivially, so that row does not count).
  const Time settled = result.lambda_updates[1].t + s.populations[0].delays.max();
  int rows_checked = 0;
  for (Index r = 0; r < result.path.rows(); ++r) {
    if (result.path.time(r) < settled) continue;
    EXPECT_LT(result.path.y(r).sum(), 1e-3) << "t = " << result.path.time(r);
    ++rows_checked;
  }
  EXPECT_GT(rows_checked, 200);
  // The rows record the rate in force: it changes exactly at the update times.
  for (Index r = 0; r < result.path.rows(); ++r) {
    double in_force = 1.0;
    for (const RateUpdate& u : result.lambda_updates)
      if (u.t <= result.path.time(r)) in_force = u.lambda;
    EXPECT_EQ(result.path.lambda(r), in_force) << "t = " << result.path.time(r);
  }
}

}  // namespace
}  // namespace popsim
