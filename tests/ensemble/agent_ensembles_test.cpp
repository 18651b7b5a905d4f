// Ensembles of the real agent simulators: the stores do not depend on the thread count, each
// replicate is simulate_exact (or simulate_tau_leap) on stream(seed, r), and bad scenarios fail
// before anything runs.
#include "popsim/ensemble/agent_ensembles.hpp"

#include <gtest/gtest.h>

#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/core/error.hpp"
#include "popsim/scenario/load.hpp"

namespace popsim {
namespace {

Scenario small_rps(const std::vector<Override>& overrides = {}) {
  const std::string text = R"(
[game]
kind = "rps"
[delays]
kind = "abs_diff"
[initial]
x = [0.6, 0.3, 0.1]
[time]
horizon = 3.0
output_step = 0.5
[agents]
N = 400
seed = 8
)";
  return parse_scenario(text, "small_rps", overrides);
}

TEST(AgentEnsembles, SameStoresOnOneAndTwoThreads) {
  const std::vector<AgentRun> runs{small_rps().agent_run(),
                                   small_rps({{"agents.N", "800"}}).agent_run()};
  const AgentEnsembles one = run_agent_ensembles(runs, {5, 3}, 1);
  const AgentEnsembles two = run_agent_ensembles(runs, {5, 3}, 2);
  EXPECT_EQ(one.events, two.events);
  EXPECT_GT(one.events, 0u);
  for (std::size_t e = 0; e < 2; ++e)
    for (int r = 0; r < one.stores[e].replicates(); ++r)
      for (Index row = 0; row < one.stores[e].rows(); ++row)
        for (Index i = 0; i < 3; ++i) {
          ASSERT_EQ(one.stores[e].x(r, row)[i], two.stores[e].x(r, row)[i]);
          ASSERT_EQ(one.stores[e].y(r, row)[i], two.stores[e].y(r, row)[i]);
        }
}

TEST(AgentEnsembles, ReplicateRIsTheSimulationOnStreamSeedR) {
  const Scenario scenario = small_rps();
  const AgentEnsembles run = run_agent_ensembles({scenario.agent_run()}, {4}, 2);
  Engine engine = stream(8, 3);
  const Trajectory alone = simulate_exact(scenario, scenario.agents, engine).path;
  ASSERT_EQ(run.stores[0].rows(), alone.rows());
  for (Index row = 0; row < alone.rows(); ++row)
    EXPECT_EQ(run.stores[0].x(3, row)[1], alone.x(row)[1]);
  EXPECT_EQ(agent_ensembles_bytes({scenario.agent_run()}, {4}),
            ReplicateStore::bytes_needed(4, 7, 3));
}

TEST(AgentEnsembles, TauLeapReplicateRIsTheLeapOnStreamSeedR) {
  const Scenario tau = small_rps({{"agents.method", "\"tau-leap\""}, {"agents.tau", "0.01"}});
  const AgentEnsembles run = run_agent_ensembles({tau.agent_run()}, {3}, 2);
  Engine engine = stream(8, 2);
  const Trajectory alone = simulate_tau_leap(tau, tau.agents, engine).path;
  ASSERT_EQ(run.stores[0].rows(), alone.rows());
  for (Index row = 0; row < alone.rows(); ++row)
    EXPECT_EQ(run.stores[0].x(2, row)[1], alone.x(row)[1]);
  // A tau that does not divide the output step: the loader rejects it, and a scenario built in
  // code fails before anything runs.
  EXPECT_THROW(small_rps({{"agents.method", "\"tau-leap\""}, {"agents.tau", "0.3"}}), InputError);
  Scenario bad = tau;
  bad.agents.tau = 0.3;
  EXPECT_THROW(run_agent_ensembles({bad.agent_run()}, {2}, 1), InputError);
}

}  // namespace
}  // namespace popsim
