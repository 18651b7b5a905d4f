// The memory estimates of the guard (simulate, ensemble, validate refuse runs that cannot fit)
// against what a run really takes: never below it, and not so far above that runs which fit are
// refused.
#include <gtest/gtest.h>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/arrival_queue.hpp"
#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/exact_engine_view.hpp"
#include "popsim/agents/detail/run_setup.hpp"
#include "popsim/agents/detail/tau_leap_buckets.hpp"
#include "popsim/agents/detail/time_queue.hpp"
#include "popsim/agents/detail/transit_store.hpp"
#include "popsim/agents/memory_estimate.hpp"
#include "popsim/ensemble/memory_estimate.hpp"
#include "popsim/ensemble/replicate_store.hpp"

namespace popsim {
namespace {

// The transit pool of a whole exact run: it only grows, so at the end it is the peak.
double measured_transit_bytes(const Scenario& s) {
  Engine rng = stream(1, 0);
  agents_detail::RunSetup run = agents_detail::set_up_run(s, s.agents, AgentMethod::kExact);
  double bytes = 0.0;
  visit_exact_engine(s, run.initial, agents_detail::initial_lambdas(run.rates), rng,
                     [&](ExactEngineView& sim) {
                       run_on_grid(sim, s, s.agents, run.rates, SimulationOptions{});
                       bytes = static_cast<double>(sim.transit_bytes());
                     });
  return bytes;
}

TEST(MemoryEstimate, ExactTransitIsAnUpperBoundOfTheRightSize) {
  // fig1 (lambda = 1) and fig2 (lambda = 0.5), the FIFOs per pair (8 bytes per agent): at most a
  // quarter of the agents travel at once, the bound min(1, lambda d_max) = 1 counts all of them:
  // within a factor 10 of the peak.
  for (double lambda : {1.0, 0.5}) {
    Scenario s = testing::paper_scenario(lambda, 30.0);
    s.agents.N = 200000;
    ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kPairQueues);
    const double measured = measured_transit_bytes(s);
    const SimulationMemory estimate = simulation_memory(s, s.agents);
    EXPECT_GE(estimate.transit, measured) << lambda;
    EXPECT_LE(estimate.transit, 10.0 * measured) << lambda;
    EXPECT_EQ(estimate.path, 301.0 * 8 * sizeof(double));  // 301 rows of t, x, y, lambda
  }
}

TEST(MemoryEstimate, TheFifosPerDelayAreAnUpperBoundOfTheRightSize) {
  // Four strategies (a rock-paper-scissors game with a fourth strategy, all of one population)
  // take the FIFOs per distinct delay, 12 bytes per agent: the bound min(1, lambda d_max) = 1
  // counts every agent, with a quarter spare for the pool's growth: within a factor 12 of the
  // peak; and exactly the formula, three distinct delays and nobody on the road at t = 0.
  Scenario s = testing::paper_scenario(1.0, 30.0);
  Matrix a(4, 4);
  a << 0, -2, 1, 0.5, 1, 0, -2, 0.5, -2, 1, 0, 0.5, -0.5, -0.5, -0.5, 0;
  s.game = Game::matrix(a, Vector::Zero(4));
  s.populations[0].delays = Delays::abs_diff(4, 1.0);
  s.populations[0].x0 = (Vector(4) << 0.5, 0.3, 0.1, 0.1).finished();
  s.populations[0].y0 = Vector::Zero(4);
  s.agents.N = 200000;
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kDelayQueues);
  const double measured = measured_transit_bytes(s);
  const double estimate = simulation_memory(s, s.agents).transit;
  EXPECT_GE(estimate, measured);
  EXPECT_LE(estimate, 12.0 * measured);
  const double per_agent = sizeof(ArrivalBlock) / static_cast<double>(kArrivalsPerBlock);
  EXPECT_NEAR(estimate, 1.25 * (200000 * per_agent + 2.0 * 3 * sizeof(ArrivalBlock)), 1e-6);
}

TEST(MemoryEstimate, CountedStagesHoldTheirCellsWhateverN) {
  // Exponential trips on fig1's 6 moves: a tree of 8 + 1 slots and 6 x 8 stage counts, the same
  // for 10^5 agents as for 10^12.
  Scenario s = testing::paper_scenario(1.0, 5.0);
  s.populations[0].delays.law = TransitLaw::exponential();
  s.agents.N = 100000;
  const double measured = measured_transit_bytes(s);
  EXPECT_EQ(simulation_memory(s, s.agents).transit, measured);
  EXPECT_EQ(measured, (9.0 + 48.0) * sizeof(Count));
  s.agents.N = 1'000'000'000'000;
  EXPECT_EQ(simulation_memory(s, s.agents).transit, measured);
}

TEST(MemoryEstimate, TheCalendarOfRandomTransitTimesIsAnUpperBound) {
  // Lognormal trips and Erlang ones (the calendar queue: a 16-byte node per agent in transit,
  // about a 4-byte ring slot each, and the indices it sorts), and exponential trips that take
  // the calendar instead of counted stages because travellers are to arrive at given times
  // (this measurement starts everyone in the game; the store is what is measured): at or above
  // the calendar's capacities at the end of the run (its peak), and within a factor 20 (about a
  // quarter of the agents travel at once, the bound counts all of them, at 64 bytes each: every
  // vector twice its peak, current_ and far_ each able to hold all).
  Scenario lognormal = testing::paper_scenario(1.0, 10.0);
  lognormal.populations[0].delays.law = TransitLaw::lognormal(0.5);
  Scenario erlang = testing::paper_scenario(1.0, 10.0);
  erlang.populations[0].delays.law = TransitLaw::erlang(4);
  Scenario exponential = testing::paper_scenario(1.0, 10.0);
  exponential.populations[0].delays.law = TransitLaw::exponential();
  exponential.populations[0].x0 = Eigen::Vector3d(0.5, 0.25, 0.1);
  exponential.populations[0].y0 = Eigen::Vector3d(0.05, 0.05, 0.05);
  exponential.populations[0].y_arrival = Eigen::Vector3d(1.5, 0.5, 1.0);
  for (Scenario* s : {&lognormal, &erlang, &exponential}) {
    s->agents.N = 200000;
    const double measured = measured_transit_bytes(*s);
    const double estimate = simulation_memory(*s, s->agents).transit;
    EXPECT_GE(measured, 0.05 * 16.0 * 200000)
        << "the calendar held its 5 % and more, not the stages' few cells";
    EXPECT_GE(estimate, measured);
    EXPECT_LE(estimate, 20.0 * measured);
  }
}

TEST(MemoryEstimate, ASlowRateBoundsTheShareInTransit) {
  // lambda d_max = 0.01 * 2: at most 2% of the agents can be in transit.
  Scenario s = testing::paper_scenario(0.01, 30.0);
  s.agents.N = 1'000'000'000'000;
  const double per_agent = sizeof(TimeBlock) / static_cast<double>(kTimesPerBlock);
  EXPECT_NEAR(simulation_memory(s, s.agents).transit, 1.25 * 0.02 * 1e12 * per_agent, 1e9);
  s.agents.method = AgentMethod::kTauLeap;  // buckets only, whatever N
  EXPECT_EQ(simulation_memory(s, s.agents).transit,
            TransitBuckets::slots_needed(s.populations[0].delays, s.agents.tau) * sizeof(double));
}

TEST(MemoryEstimate, ABatchStoresEveryReplicateAndRunsThreadsAtOnce) {
  Scenario s = testing::paper_scenario(1.0, 30.0);
  s.agents.N = 1000;
  const SimulationMemory one = simulation_memory(s, s.agents);
  const BatchMemory batch = batch_memory({s.agent_run(), s.agent_run()}, {64, 3}, 8);
  EXPECT_EQ(batch.store, static_cast<double>(ReplicateStore::bytes_needed(67, 301, 3)));
  EXPECT_EQ(batch.simulations, 8 * one.total());
  EXPECT_EQ(batch_memory({s.agent_run()}, {2}, 8).simulations, 2 * one.total());
}

}  // namespace
}  // namespace popsim
