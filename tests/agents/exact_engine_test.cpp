// The exact simulator step by step: conservation after every event, the one-FIFO-per-pair
// transit, zero-delay switches, determinism and the output grid.
#include "popsim/agents/detail/exact_engine_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/reference_engine.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"

namespace popsim {
namespace {

using testing::paper_fig1;
using testing::paper_fig3;

// Delays with one zero off-diagonal pair (1 -> 2 joins at once) and different positive ones.
Scenario mixed_delay_scenario(Count population) {
  Scenario s = paper_fig1(population, 6.0);
  s.populations[0].delays.d(0, 1) = 0.0;
  s.populations[0].delays.d(2, 1) = 0.3;
  return s;
}

// Steps any simulator event by event to `until`, changing lambda at t = 2, and checks after
// every event that in-game plus in-transit agents equal N.
template <class Simulator>
std::uint64_t step_and_check_conservation(Simulator& sim, Time until) {
  std::uint64_t events = 0;
  bool lowered = false;
  for (;;) {
    const Time limit = lowered ? until : 2.0;
    const AgentEvent event = sim.advance(limit);
    if (event == AgentEvent::kNone) {
      if (lowered) break;
      sim.set_lambda(0.4);
      lowered = true;
      continue;
    }
    events += counts_as_event(event) ? 1 : 0;
    EXPECT_TRUE(sim.conserved());
    EXPECT_GE(sim.counts().minCoeff(), 0);
    if (!sim.conserved()) break;
  }
  EXPECT_EQ(sim.time(), until);
  return events;
}

TEST(ExactEngine, ConservesAgentsAfterEveryEvent) {
  const Scenario s = mixed_delay_scenario(3000);
  Engine rng = stream(3, 0);
  const CountVector initial = initial_counts(s.populations[0].x0, s.agents.N);
  visit_exact_engine(s, initial, 1.0, rng, [&](ExactEngineView& sim) {
    const std::uint64_t events = step_and_check_conservation(sim, 6.0);
    EXPECT_EQ(events, sim.switches() + sim.arrivals());
    EXPECT_GT(sim.arrivals(), 100u);
    CountVector to;
    sim.in_transit_to(to);
    EXPECT_EQ(to.sum(), sim.in_transit());
  });
}

TEST(ReferenceEngine, ConservesAgentsAfterEveryEvent) {
  const Scenario s = mixed_delay_scenario(3000);
  Engine rng = stream(3, 0);
  ReferenceEngine sim(s, initial_counts(s.populations[0].x0, s.agents.N), 1.0, rng);
  EXPECT_GT(step_and_check_conservation(sim, 6.0), 100u);
  CountVector to;
  sim.in_transit_to(to);
  EXPECT_EQ(to.sum(), sim.in_transit());
}

TEST(ExactEngine, ZeroDelaySwitchesNeverEnterTransit) {
  Scenario s = paper_fig1(500, 3.0);
  s.populations[0].delays = Delays::none(3);
  Engine rng = stream(4, 0);
  visit_exact_engine(s, initial_counts(s.populations[0].x0, 500), 1.0, rng,
                     [&](ExactEngineView& sim) {
                       Count most_in_transit = 0;
                       while (sim.advance(3.0) != AgentEvent::kNone)
                         most_in_transit = std::max(most_in_transit, sim.in_transit());
                       EXPECT_EQ(most_in_transit, 0);
                       EXPECT_GT(sim.switches(), 50u);
                       EXPECT_EQ(sim.arrivals(), 0u);
                     });
}

// A rate of 0 is refused in scenarios (rate.lambda > 0), but a policy may drive the engine to
// it: nothing may happen then, and the engine must not spin.
TEST(ExactEngine, ZeroRateFreezesThePopulation) {
  const Scenario s = paper_fig1(1000, 2.0);
  Engine rng = stream(1, 0);
  const CountVector initial = initial_counts(s.populations[0].x0, s.agents.N);
  visit_exact_engine(s, initial, 0.0, rng, [&](ExactEngineView& sim) {
    EXPECT_EQ(sim.advance(2.0), AgentEvent::kNone);
    EXPECT_EQ(sim.time(), 2.0);
    EXPECT_EQ(sim.switches(), 0u);
    EXPECT_EQ(CountVector(sim.counts()), initial);
  });
}

TEST(SimulateExact, RowsAtExactGridTimesStartingFromX0) {
  const Scenario s = paper_fig1(10000, 3.0);
  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_exact(s, s.agents, rng);
  ASSERT_EQ(result.path.rows(), 31);
  for (Index r = 0; r < result.path.rows(); ++r)
    EXPECT_EQ(result.path.time(r), static_cast<double>(r) / 10.0);
  EXPECT_EQ(result.path.x(0), s.populations[0].x0);
  EXPECT_EQ(result.path.y(0).sum(), 0.0);
  for (Index r = 0; r < result.path.rows(); ++r) {
    EXPECT_NEAR(result.path.x(r).sum() + result.path.y(r).sum(), 1.0, 1e-12);
    EXPECT_EQ(result.path.lambda(r), 1.0);
  }
  // Nothing arrives before t = 1 (the shortest delay), so y only grows until then.
  EXPECT_GT(result.path.y(10).sum(), result.path.y(5).sum());
  EXPECT_GT(result.events, 1000u);
  ASSERT_EQ(result.lambda_updates.size(), 1u);
  EXPECT_EQ(result.lambda_updates[0].lambda, 1.0);
}

TEST(SimulateExact, SameSeedSamePathOtherSeedOtherPath) {
  const Scenario s = paper_fig3(2000, 8.0);
  Engine a = stream(9, 0), b = stream(9, 0), c = stream(9, 1);
  const SimulationResult ra = simulate_exact(s, s.agents, a);
  const SimulationResult rb = simulate_exact(s, s.agents, b);
  const SimulationResult rc = simulate_exact(s, s.agents, c);
  ASSERT_EQ(ra.path.rows(), rb.path.rows());
  bool differs = false;
  for (Index r = 0; r < ra.path.rows(); ++r) {
    EXPECT_EQ(ra.path.x(r), rb.path.x(r));
    EXPECT_EQ(ra.path.y(r), rb.path.y(r));
    EXPECT_EQ(ra.path.lambda(r), rb.path.lambda(r));
    differs = differs || ra.path.x(r) != rc.path.x(r);
  }
  EXPECT_EQ(ra.events, rb.events);
  EXPECT_TRUE(differs);
}

TEST(SimulateExact, EveryGameAndProtocolRunsAndConserves) {
  Scenario s = paper_fig1(3000, 4.0);
  const std::vector<Protocol> protocols = {Protocol{Smith{0.1}}, Protocol{Bnn{0.1}},
                                           Protocol{Pairwise{0.3}}, Protocol{Logit{0.5}}};
  const std::vector<Game> games = {Game::rps(1.0, 2.0),
                                   Game::congestion((Vector(3) << 0.1, 0.2, 0.3).finished(),
                                                    (Vector(3) << 1.0, 1.0, 2.0).finished(), 1.5)};
  for (const Game& game : games) {
    for (const Protocol& protocol : protocols) {
      s.game = game;
      s.populations[0].protocol = protocol;
      Engine rng = stream(2, 0);
      const SimulationResult result = simulate_exact(s, s.agents, rng);
      EXPECT_GT(result.events, 100u) << game.kind() << " " << protocol.kind();
      const Index last = result.path.rows() - 1;
      EXPECT_NEAR(result.path.x(last).sum() + result.path.y(last).sum(), 1.0, 1e-12);
    }
  }
}

TEST(SimulateExact, StopFlagEndsTheRunEarly) {
  const Scenario s = paper_fig1(100000, 30.0);
  const std::atomic<bool> stop{true};
  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_exact(s, s.agents, rng, SimulationOptions{&stop});
  EXPECT_TRUE(result.interrupted);
  EXPECT_LT(result.path.rows(), 301);
  EXPECT_LE(result.events, 10000u);
}

TEST(SimulateExact, TheProcessWideStopRequestEndsTheRunEarly) {
  const Scenario s = paper_fig1(100000, 30.0);
  request_stop();
  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_exact(s, s.agents, rng);
  clear_stop_request();
  EXPECT_TRUE(result.interrupted);
  EXPECT_LT(result.path.rows(), 301);
}

// A game with a non-finite payoff is refused before anything runs (game.A); the engine itself,
// handed one, stops with a RuntimeFailure rather than run on NaN rates.
TEST(SimulateExact, NonFinitePayoffsFailLoudly) {
  Scenario s = paper_fig1(1000, 2.0);
  Matrix A = Matrix::Zero(3, 3);
  A(0, 1) = std::numeric_limits<double>::infinity();
  s.game = Game::matrix(A, Vector::Zero(3));
  Engine rng = stream(1, 0);
  try {
    simulate_exact(s, s.agents, rng);
    ADD_FAILURE() << "a non-finite game was simulated";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "game.A");
  }
  EXPECT_THROW(visit_exact_engine(s, initial_counts(s.populations[0].x0, s.agents.N), 1.0, rng,
                                  [](ExactEngineView& sim) { sim.advance(2.0); }),
               RuntimeFailure);
}

TEST(SimulateExact, RejectsWhatItCannotSimulate) {
  Engine rng = stream(1, 0);
  Scenario s = paper_fig1(0);
  EXPECT_THROW(simulate_exact(s, s.agents, rng), InputError);
  s = paper_fig1(100);
  s.populations[0].x0 = Vector::Constant(2, 0.5);
  EXPECT_THROW(simulate_exact(s, s.agents, rng), InputError);
  s = paper_fig1(100);
  s.time.output_step = 0.0;
  EXPECT_THROW(simulate_exact(s, s.agents, rng), InputError);
  s = paper_fig1(100);
  s.agents.control_step = -1.0;
  EXPECT_THROW(simulate_exact(s, s.agents, rng), InputError);
  s = paper_fig1(100);
  s.populations[0].x0 << 0.6, 0.6, 0.1;
  try {
    simulate_exact(s, s.agents, rng);
    ADD_FAILURE() << "x0 off the simplex accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "initial.x");
  }
}

TEST(InitialCounts, SumToNAndStayWithinOneOfNx0) {
  const Vector x0 = (Vector(4) << 0.1, 0.2, 0.3, 0.4).finished();
  for (const Count population : {Count{1}, Count{7}, Count{1000}, Count{1000000000}}) {
    const CountVector c = initial_counts(x0, population);
    EXPECT_EQ(c.sum(), population);
    for (Index i = 0; i < 4; ++i)
      EXPECT_LT(std::abs(static_cast<double>(c[i]) - x0[i] * static_cast<double>(population)), 1.0);
  }
  EXPECT_EQ(initial_counts((Vector(3) << 0.6, 0.3, 0.1).finished(), 100000),
            (CountVector(3) << 60000, 30000, 10000).finished());
}

TEST(InitialCounts, LargestRemaindersWithTiesInIndexOrder) {
  // 7 x (0.7, 0.1, 0.1, 0.1) = (4.9, 0.7, 0.7, 0.7): floors (4, 0, 0, 0), three agents left
  // for the remainders 0.9 > 0.7 = 0.7 = 0.7: strategies 1, 2, 3 in that order.
  EXPECT_EQ(initial_counts((Vector(4) << 0.7, 0.1, 0.1, 0.1).finished(), 7),
            (CountVector(4) << 5, 1, 1, 0).finished());
  // Equal shares are treated alike wherever they stand: the same counts, moved with them.
  EXPECT_EQ(initial_counts((Vector(4) << 0.1, 0.1, 0.7, 0.1).finished(), 7),
            (CountVector(4) << 1, 1, 5, 0).finished());
  // The barycenter of 3 for 100 agents: 33.3 each, the one left goes to the first.
  const Vector third = Vector::Constant(3, 1.0 / 3.0);
  EXPECT_EQ(initial_counts(third, 100), (CountVector(3) << 34, 33, 33).finished());
  // 5 x (0.5, 0.5) = (2.5, 2.5): the first gets the odd agent.
  EXPECT_EQ(initial_counts((Vector(2) << 0.5, 0.5).finished(), 5),
            (CountVector(2) << 3, 2).finished());
}

}  // namespace
}  // namespace popsim
