// The tau-leap simulator step by step: exact conservation and non-negativity after every leap
// (grid, non-grid and zero delays), the transit buckets' timing, the binomial draws at 10^12
// trials, the input checks, determinism and the output grid.
#include "popsim/agents/tau_leap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/tau_leap_binomial.hpp"
#include "popsim/agents/detail/tau_leap_buckets.hpp"
#include "popsim/agents/detail/tau_leap_engine.hpp"
#include "popsim/core/error.hpp"
#include "popsim/scenario/load.hpp"
#include "popsim/scenario/run.hpp"
#include "test_paths.hpp"

namespace popsim {
namespace {

using testing::paper_fig1;
using testing::paper_fig3;

const std::string kNongrid =
    std::string(POPSIM_TEST_DATA) + "/../../tools/scenarios/examples/four_strategy_nongrid.toml";

Scenario tau_leap(Scenario s, double tau) {
  s.agents.method = AgentMethod::kTauLeap;
  s.agents.tau = tau;
  return s;
}

// Leaps to `until` with either scheme, changing lambda at t = 2, and checks after every leap
// that the counts are non-negative and that in-game plus in-transit agents equal N exactly.
void leap_and_check(const Scenario& s, Time until, std::uint64_t seed, TauLeapScheme scheme);

void leap_and_check(const Scenario& s, Time until, std::uint64_t seed) {
  for (const TauLeapScheme scheme : {TauLeapScheme::kFirstOrder, TauLeapScheme::kMidpoint})
    leap_and_check(s, until, seed, scheme);
}

void leap_and_check(const Scenario& s, Time until, std::uint64_t seed, TauLeapScheme scheme) {
  Engine rng = stream(seed, 0);
  const CountVector initial = initial_counts(s.populations[0].x0, s.agents.N);
  const auto lowering_step = static_cast<std::uint64_t>(std::llround(2.0 / s.agents.tau));
  with_tau_leap_engine(s, initial, 1.0, s.agents.tau, scheme, rng, [&](auto& sim) {
    std::uint64_t leaps = 0;
    while (sim.advance(until) != AgentEvent::kNone) {
      ++leaps;
      if (sim.steps() == lowering_step) sim.set_lambda(0.4);
      ASSERT_GE(sim.counts().minCoeff(), 0) << "t = " << sim.time();
      ASSERT_EQ(sim.counts().sum() + sim.in_transit(), s.agents.N) << "t = " << sim.time();
    }
    EXPECT_EQ(leaps, static_cast<std::uint64_t>(std::llround(until / s.agents.tau)));
    EXPECT_GT(sim.departures(), 0u);
  });
}

TEST(TauLeap, ConservesAgentsExactlyOnGridDelays) {
  leap_and_check(tau_leap(paper_fig1(1'000'000'000'000), 0.01), 30.0, 1);
  leap_and_check(tau_leap(paper_fig1(1000), 0.01), 30.0, 2);  // small counts, many zeros
}

TEST(TauLeap, ConservesAgentsExactlyOnNonGridAndZeroDelays) {
  leap_and_check(tau_leap(load_scenario(kNongrid), 0.01), 20.0, 3);
  Scenario zero = tau_leap(paper_fig1(1'000'000), 0.01);
  zero.populations[0].delays = Delays::none(3);
  leap_and_check(zero, 10.0, 4);
  Scenario mixed = tau_leap(paper_fig1(1'000'000), 0.1);
  mixed.populations[0].delays.d(0, 1) = 0.0;   // joins at once
  mixed.populations[0].delays.d(2, 1) = 0.03;  // shorter than a leap: m = 0, f = 0.3
  mixed.populations[0].delays.d(1, 0) = 0.25;  // m = 2, f = 0.5
  leap_and_check(mixed, 10.0, 5);
}

TEST(TauLeap, EveryRowOfTheNonGridPathSumsToOne) {
  Scenario s = tau_leap(load_scenario(kNongrid), 0.01);
  s.agents.N = 1'000'000'000;
  s.time.horizon = 20.0;
  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_tau_leap(s, s.agents, rng);
  ASSERT_EQ(result.path.rows(), 201);
  for (Index r = 0; r < result.path.rows(); ++r) {
    EXPECT_GE(result.path.x(r).minCoeff(), 0.0);
    EXPECT_GE(result.path.y(r).minCoeff(), 0.0);
    // Shares of integer counts that sum to N: one rounding per share.
    EXPECT_NEAR(result.path.x(r).sum() + result.path.y(r).sum(), 1.0, 1e-14);
  }
}

TEST(TransitBuckets, GridDelayWaitsExactlyItsSteps) {
  const Delays delays = Delays::uniform(2, 0.3);  // 0.3 / 0.1 = 2.9999999999999996 snaps to 3
  TransitBuckets buckets(delays, 0.1);
  Engine rng = stream(1, 0);
  const int pair = buckets.pair_of(0, 1);
  ASSERT_NE(pair, TransitBuckets::kNoPair);
  EXPECT_EQ(buckets.slots(), 8u);  // two rings of m + 1 = 4
  buckets.depart(pair, 1000, rng);
  for (int step = 0; step < 3; ++step) {
    EXPECT_EQ(buckets.release(pair), 0) << step;
    buckets.next_step();
  }
  EXPECT_EQ(buckets.total(), 1000);
  EXPECT_EQ(buckets.release(pair), 1000);
  EXPECT_EQ(buckets.total(), 0);
}

TEST(TransitBuckets, NonGridDelaySplitsBetweenNeighbouringSlots) {
  const Delays delays = Delays::uniform(2, 0.25);  // 2.5 steps of 0.1
  TransitBuckets buckets(delays, 0.1);
  Engine rng = stream(2, 0);
  const int pair = buckets.pair_of(1, 0);
  constexpr Count kDeparted = 1'000'000;
  buckets.depart(pair, kDeparted, rng);
  CountVector to(2);
  buckets.in_transit_to(to);
  EXPECT_EQ(to[0], kDeparted);
  EXPECT_EQ(to[1], 0);
  Count released[4];
  for (Count& r : released) {
    r = buckets.release(pair);
    buckets.next_step();
  }
  EXPECT_EQ(released[0] + released[1], 0);
  EXPECT_EQ(released[2] + released[3], kDeparted);
  // Binomial(10^6, 0.5) for the late ones: sd 500, 5 sd is 2500.
  EXPECT_NEAR(static_cast<double>(released[3]), 0.5 * static_cast<double>(kDeparted), 2500.0);
}

// A uniform transit time on [0.2, 0.6] (mean 0.4, spread 0.5) with tau = 0.1: a departure of
// step 0 arrives in step floor(U + T / tau), U uniform on [0, 1); the released shares against
// that probability computed here by a fine midpoint rule over U, within 5 binomial sd.
TEST(TransitBuckets, RandomDelaySplitsOverTheDiscretisedLaw) {
  Delays delays = Delays::uniform(2, 0.4);
  delays.law = TransitLaw::uniform(0.5);
  TransitBuckets buckets(delays, 0.1);
  Engine rng = stream(4, 0);
  const int pair = buckets.pair_of(0, 1);
  constexpr Count kDeparted = 1'000'000;
  buckets.depart(pair, kDeparted, rng);
  Count released_total = 0;
  for (int m = 0; m < 10; ++m) {
    double p = 0.0;
    constexpr int kGrid = 20000;
    for (int g = 0; g < kGrid; ++g) {
      const double u = (g + 0.5) / kGrid;  // T / tau in [m - u, m + 1 - u), T / tau on [2, 6]
      const double lo = std::clamp(m - u, 2.0, 6.0), hi = std::clamp(m + 1 - u, 2.0, 6.0);
      p += (hi - lo) / 4.0 / kGrid;
    }
    const Count released = buckets.release(pair);
    released_total += released;
    const double sd = std::sqrt(kDeparted * p * (1.0 - p));
    EXPECT_NEAR(static_cast<double>(released), kDeparted * p, 5.0 * sd + 1.0) << "step " << m;
    buckets.next_step();
  }
  EXPECT_EQ(released_total, kDeparted);  // everybody arrives, by step 7 at the latest
  EXPECT_EQ(buckets.total(), 0);
}

TEST(TauLeapBinomial, ExactIntegersWithTheRightMomentsAtTenToTheTwelveTrials) {
  Engine rng = stream(7, 0);
  constexpr Count kTrials = 1'000'000'000'000;
  for (const double p : {0.3, 0.7, 2e-12, 1.0 - 1e-9}) {
    constexpr int kDraws = 4000;
    double sum = 0.0, sum2 = 0.0;
    for (int k = 0; k < kDraws; ++k) {
      const Count drawn = draw_binomial(rng, kTrials, p);
      ASSERT_GE(drawn, 0);
      ASSERT_LE(drawn, kTrials);
      const double centred = static_cast<double>(drawn) - static_cast<double>(kTrials) * p;
      sum += centred;
      sum2 += centred * centred;
    }
    const double variance = static_cast<double>(kTrials) * p * (1.0 - p);
    // The sample mean is within 5 standard errors; the sample variance (of 4000 draws, relative
    // sd sqrt(2 / 4000) = 2.2%) within 12%.
    EXPECT_NEAR(sum / kDraws, 0.0, 5.0 * std::sqrt(variance / kDraws)) << p;
    EXPECT_NEAR(sum2 / kDraws / variance, 1.0, 0.12) << p;
  }
  EXPECT_EQ(draw_binomial(rng, kTrials, 0.0), 0);
  EXPECT_EQ(draw_binomial(rng, kTrials, 1.0), kTrials);
  EXPECT_EQ(draw_binomial(rng, 0, 0.5), 0);
}

TEST(TauLeapBinomial, MultinomialNeverDrawsMoreThanThereAre) {
  Engine rng = stream(8, 0);
  const double probability[3] = {0.5, 0.3, 0.2};  // sums to 1: nobody is left over
  Count out[3];
  for (int k = 0; k < 1000; ++k) {
    const Count trials = k;
    const Count drawn = draw_multinomial(
        rng, trials, 3, [&](Index i) { return probability[i]; }, out);
    ASSERT_EQ(drawn, trials);
    ASSERT_EQ(out[0] + out[1] + out[2], trials);
    ASSERT_GE(std::min({out[0], out[1], out[2]}), 0);
  }
}

TEST(TauLeap, SameSeedSamePathAndEventsCountAgents) {
  const Scenario s = tau_leap(paper_fig1(1'000'000, 10.0), 0.01);
  Engine a = stream(5, 0), b = stream(5, 0);
  const SimulationResult first = simulate_tau_leap(s, s.agents, a);
  const SimulationResult second = simulate_tau_leap(s, s.agents, b);
  ASSERT_EQ(first.path.rows(), 101);
  for (Index r = 0; r < first.path.rows(); ++r) {
    EXPECT_EQ(first.path.time(r), static_cast<double>(r) / 10.0) << r;  // as TimeGrid computes
    EXPECT_EQ(first.path.x(r), second.path.x(r));
  }
  EXPECT_EQ(first.events, second.events);
  // About a tenth of 10^6 agents in transit, each departing and arriving: far more events than
  // the 1000 leaps the driver saw.
  EXPECT_GT(first.events, 100'000u);
  EXPECT_EQ(first.path.x(0), s.populations[0].x0);
}

TEST(TauLeap, RatePolicyChangesLambdaAsInTheExactMethod) {
  Engine rng = stream(1, 0);
  const Scenario s = tau_leap(paper_fig3(1'000'000'000), 0.002);
  const SimulationResult result = simulate_tau_leap(s, s.agents, rng);
  ASSERT_GE(result.lambda_updates.size(), 2u);
  EXPECT_EQ(result.lambda_updates.front().t, 0.0);
  // Algorithm 1 waits 2 d_max = 4 before its first update.
  EXPECT_GE(result.lambda_updates[1].t, 4.0);
  EXPECT_LT(result.lambda_updates[1].lambda, 1.0);
}

TEST(TauLeap, RejectsStepsThatAreNotWholeLeaps) {
  Scenario s = tau_leap(paper_fig1(1000), 0.003);  // 0.1 / 0.003 = 33.3
  Engine rng = stream(1, 0);
  try {
    simulate_agents(s, rng);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "agents.tau");
    EXPECT_NE(std::string(e.what()).find("time.output_step"), std::string::npos) << e.what();
  }
  s.agents.tau = 0.02;  // divides 0.1 but not control_step = 0.01
  EXPECT_THROW(check_agent_inputs(s, s.agents), InputError);
  s.agents.tau = 0.01;
  EXPECT_NO_THROW(check_agent_inputs(s, s.agents));
  s.populations[0].delays = Delays::uniform(3, 1e7);  // 6 pairs of 10^9 slots
  EXPECT_THROW(check_agent_inputs(s, s.agents), InputError);
}

TEST(TauLeap, NonFiniteRatesAreARuntimeFailure) {
  Scenario s = tau_leap(paper_fig1(1000, 1.0), 0.01);
  s.game = Game::matrix(Matrix::Constant(3, 3, std::numeric_limits<double>::quiet_NaN()),
                        Vector::Zero(3));
  Engine rng = stream(1, 0);
  EXPECT_THROW(simulate_tau_leap(s, s.agents, rng), InputError);  // refused up front (game.A)
  EXPECT_THROW(
      with_tau_leap_engine(s, initial_counts(s.populations[0].x0, s.agents.N), 1.0, s.agents.tau,
                           s.agents.scheme, rng, [](auto& sim) { return sim.advance(1.0); }),
      RuntimeFailure);
}

}  // namespace
}  // namespace popsim
