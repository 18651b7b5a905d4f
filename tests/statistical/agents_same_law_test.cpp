// The exact simulator and the per-agent reference have the same law: two-sample
// Kolmogorov-Smirnov tests of x_1(t), x_3(t), y(t) and lambda(t) at several times over many
// independent replicates (the two simulators draw from different seeds, so the samples are
// independent). Significance: each scenario's family of tests has level 1e-3 (Bonferroni over
// its tests); with ties in the discrete shares the KS test is conservative, so the real chance
// that a correct implementation fails is lower still. Power: with 3000 replicates a 10% error in
// rho fails all three scenarios (checked by hand when the test was written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "../under_sanitizer.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/simulate.hpp"
#include "two_sample_ks.hpp"

namespace popsim {
namespace {

using Simulate = std::function<SimulationResult(const Scenario&, Engine&)>;

// One sample per replicate for each (quantity, row) pair.
std::vector<std::vector<double>> sample(const Scenario& s, const Simulate& simulate,
                                        std::uint64_t seed, int replicates,
                                        const std::vector<Index>& rows) {
  std::vector<std::vector<double>> samples(4 * rows.size());
  for (int r = 0; r < replicates; ++r) {
    Engine rng = stream(seed, static_cast<std::uint64_t>(r));
    const SimulationResult result = simulate(s, rng);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Index row = rows[k];
      samples[4 * k + 0].push_back(result.path.x(row)[0]);
      samples[4 * k + 1].push_back(result.path.x(row)[2]);
      samples[4 * k + 2].push_back(result.path.y(row).sum());
      samples[4 * k + 3].push_back(result.path.lambda(row));
    }
  }
  return samples;
}

void expect_same_law(const Scenario& s, const std::vector<Index>& rows, int replicates) {
  const Simulate exact = [](const Scenario& sc, Engine& e) {
    return simulate_exact(sc, sc.agents, e);
  };
  const Simulate reference = [](const Scenario& sc, Engine& e) {
    return simulate_reference(sc, sc.agents, e);
  };
  const auto a = sample(s, exact, 1001, replicates, rows);
  const auto b = sample(s, reference, 2002, replicates, rows);
  const char* names[] = {"x1", "x3", "y", "lambda"};
  const double smallest = testing::expect_same_laws(a, b, [&](std::size_t q) {
    return s.name + ": " + names[q % 4] +
           " at t = " + std::to_string(static_cast<double>(rows[q / 4]) / 10.0);
  });
  ::testing::Test::RecordProperty("smallest_p_" + s.name, std::to_string(smallest));
}

TEST(AgentsSameLaw, Fig1WithTransitDelays) {
  Scenario s = testing::paper_fig1(60, 6.0);
  expect_same_law(s, {5, 15, 30, 60}, 3000);
}

TEST(AgentsSameLaw, Fig3WithAlgorithm1ChangingLambda) {
  // Algorithm 1 may update from t = 2 d_max = 4 on: the samples at t = 6 and 10 see it.
  Scenario s = testing::paper_fig3(60, 10.0);
  expect_same_law(s, {20, 60, 100}, 3000);
}

TEST(AgentsSameLaw, BnnWithAZeroDelayPair) {
  Scenario s = testing::paper_fig1(40, 5.0);
  s.name = "bnn-mixed";
  s.populations[0].protocol = Protocol{Bnn{0.2}};
  s.populations[0].delays.d(0, 1) = 0.0;  // 1 -> 2 joins at once
  s.populations[0].delays.d(2, 0) = 0.35;
  expect_same_law(s, {5, 20, 50}, 3000);
}

TEST(AgentsSameLaw, SmithPowerWithSquaredGaps) {
  Scenario s = testing::paper_fig1(60, 6.0);
  s.name = "smith-power";
  s.populations[0].protocol = Protocol{SmithPower{0.08, 2.0}};  // rho_max = 0.1 on the paper's game
  expect_same_law(s, {5, 15, 30, 60}, 3000);
}

// Fig1 at N = 60 with every pair's transit time drawn from `law` (the same means).
Scenario fig1_with_transit_law(const std::string& name, const TransitLaw& law) {
  Scenario s = testing::paper_fig1(60, 6.0);
  s.name = name;
  s.populations[0].delays.law = law;
  return s;
}

// Random transit times: the exact simulator's calendar queue of arrival times against the
// reference, where every agent draws its own delay.
TEST(AgentsSameLaw, Fig1WithUniformTransitTimes) {
  expect_same_law(fig1_with_transit_law("uniform-delays", TransitLaw::uniform(0.8)),
                  {5, 15, 30, 60}, 3000);
}

// Exponential laws: the exact simulator's counted stages (StagedTransit: no arrival times, one
// exponential completion per trip) against the reference's per-agent draws.
TEST(AgentsSameLaw, Fig1WithExponentialTransitTimesInCountedStages) {
  const Scenario s = fig1_with_transit_law("exponential-stages", TransitLaw::exponential());
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kStages);
  expect_same_law(s, {5, 15, 30, 60}, 3000);
}

// Erlang laws (an exponential pair among them): each trip drawn at departure as the sum of k
// exponentials into the calendar queue (RandomTransit).
TEST(AgentsSameLaw, Fig1WithErlangTransitTimesDrawnPerTrip) {
  Scenario s = fig1_with_transit_law("erlang-calendar", TransitLaw::erlang(4));
  s.populations[0].delays.pair_laws.push_back({0, 2, TransitLaw::exponential()});
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kCalendar);
  expect_same_law(s, {5, 15, 30, 60}, 3000);
}

TEST(AgentsSameLaw, Fig3WithLognormalTransitTimes) {
  Scenario s = testing::paper_fig3(60, 10.0);
  s.name = "lognormal-delays";
  s.populations[0].delays.law = TransitLaw::lognormal(1.0);
  s.populations[0].delays.pair_laws.push_back({0, 2, TransitLaw::erlang(3)});
  expect_same_law(s, {20, 60, 100}, 3000);
}

// Agents already on the road at t = 0 (initial.y, 15% of them): the exact simulator's FIFOs
// (fixed delays: the initial arrivals are placed in time order before any departure) and calendar
// (uniform and lognormal laws: the residuals drawn from size-biased trips) against the
// reference, which gives each such agent its own arrival time the same way.
Scenario started_on_the_road(const std::string& name, const TransitLaw& law) {
  Scenario s = fig1_with_transit_law(name, law);
  s.populations[0].x0 = Eigen::Vector3d(0.5, 0.25, 0.1);
  s.populations[0].y0 = Eigen::Vector3d(0.05, 0.05, 0.05);
  return s;
}

TEST(AgentsSameLaw, Fig1StartedOnTheRoadWithFixedDelays) {
  expect_same_law(started_on_the_road("road-fixed", TransitLaw::fixed()), {3, 10, 20, 60}, 3000);
}

TEST(AgentsSameLaw, Fig1StartedOnTheRoadWithRandomTransitTimes) {
  Scenario s = started_on_the_road("road-random", TransitLaw::uniform(0.8));
  s.populations[0].delays.pair_laws.push_back({0, 2, TransitLaw::lognormal(1.0)});
  expect_same_law(s, {3, 10, 20, 60}, 3000);
}

// Counted stages: each agent on the road is counted on its move (the renewal residual of an
// exponential trip is the same exponential); the reference draws its remaining time.
TEST(AgentsSameLaw, Fig1StartedOnTheRoadInCountedStages) {
  Scenario s = started_on_the_road("road-stages", TransitLaw::exponential());
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kStages);
  expect_same_law(s, {3, 10, 20, 60}, 3000);
}

// Erlang trips on the calendar: each agent on the road draws its residual from a size-biased
// trip, as the reference does.
TEST(AgentsSameLaw, Fig1StartedOnTheRoadWithErlangTransitTimes) {
  Scenario s = started_on_the_road("road-erlang", TransitLaw::erlang(3));
  s.populations[0].delays.pair_laws.push_back({2, 0, TransitLaw::exponential()});
  ASSERT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kCalendar);
  expect_same_law(s, {3, 10, 20, 60}, 3000);
}

// The same travellers all arriving at given times (initial.y_arrival): the FIFOs receive them
// before any departure (each time within the moves it travels on), the calendar likewise; the
// arrivals at 0.5 and 1.5 fall between the sampled rows 0.3, 1.0 and 2.0.
TEST(AgentsSameLaw, Fig1StartedOnTheRoadArrivingAtGivenTimes) {
  Scenario s = started_on_the_road("road-arrival-fixed", TransitLaw::fixed());
  s.populations[0].y_arrival = Eigen::Vector3d(1.5, 0.5, 1.0);
  expect_same_law(s, {3, 10, 20, 60}, 3000);
  s.name = "road-arrival-random";
  s.populations[0].delays.law = TransitLaw::uniform(0.8);
  s.populations[0].delays.pair_laws.push_back({0, 2, TransitLaw::lognormal(1.0)});
  expect_same_law(s, {3, 10, 20, 60}, 3000);
}

// Exponential laws alone take counted stages, which hold no arrival times: travellers arriving
// at given times put the engine on the calendar instead (counted_stages_fit).
TEST(AgentsSameLaw, Fig1ArrivingAtGivenTimesWithExponentialTransitTimes) {
  Scenario s = started_on_the_road("road-arrival-exponential", TransitLaw::exponential());
  EXPECT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kStages);
  s.populations[0].y_arrival = Eigen::Vector3d(1.5, 0.5, 1.0);
  EXPECT_EQ(transit_store_for(s, flat_delays(s)), TransitStore::kCalendar);
  expect_same_law(s, {3, 10, 20, 60}, 3000);
}

// 4 to 13 strategies: the engine of any n with the protocols' kernels, thinned against a bound
// on the total rate after count changes (rate_bound.hpp; GapRates from 14 strategies is thinned
// too: gap_rates_same_law_test.cpp). N = 400 so that the bound stays within its 5 % of the
// exact rate over several events and candidates are rejected (thinning_test.cpp counts them).
Scenario dense_for_thinning(const std::string& name, Index n, Protocol protocol) {
  Matrix A(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      A(i, j) = std::cos(0.9 * static_cast<double>(i) + 1.1 * static_cast<double>(j * j));
  Scenario s = testing::paper_fig1(400, 12.0);
  s.name = name;
  s.game = Game::matrix(A, Vector::Zero(n));
  s.populations[0].protocol = std::move(protocol);
  s.populations[0].delays = Delays::abs_diff(n, 0.3);
  s.populations[0].delays.d(1, 3) = 0.0;  // 2 -> 4 joins at once
  s.populations[0].x0 = Vector::Zero(n);
  for (Index i = 0; i < n; ++i)
    s.populations[0].x0[i] = 1.0 + 0.9 * std::sin(1.3 * static_cast<double>(i));
  s.populations[0].x0 /= s.populations[0].x0.sum();
  return s;
}

TEST(AgentsSameLaw, SmithOnADense6StrategyGameThinned) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP()
      << "3000 replicates: seconds in release, a minute and a half under ASan (the "
         "thinned engine runs there in the congestion case and tests/agents/thinning_test)";
#endif
  expect_same_law(dense_for_thinning("smith-thinned-6", 6, Protocol{Smith{0.1}}), {10, 40, 120},
                  3000);
}

TEST(AgentsSameLaw, PairwiseOnADense6StrategyGameThinned) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP()
      << "3000 replicates: seconds in release, a minute and a half under ASan (the "
         "thinned engine runs there in the congestion case and tests/agents/thinning_test)";
#endif
  expect_same_law(dense_for_thinning("pairwise-thinned-6", 6, Protocol{Pairwise{0.5}}),
                  {10, 40, 120}, 3000);
}

TEST(AgentsSameLaw, SmithOnADense10StrategyGameThinned) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP()
      << "3000 replicates of 10 strategies: seconds in release, minutes under ASan (the "
         "thinned engine runs there in the congestion case and tests/agents/thinning_test)";
#endif
  expect_same_law(dense_for_thinning("smith-thinned-10", 10, Protocol{Smith{0.06}}), {10, 40, 120},
                  3000);
}

TEST(AgentsSameLaw, PairwiseOnADense10StrategyGameThinned) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP()
      << "3000 replicates of 10 strategies: seconds in release, minutes under ASan (the "
         "thinned engine runs there in the congestion case and tests/agents/thinning_test)";
#endif
  expect_same_law(dense_for_thinning("pairwise-thinned-10", 10, Protocol{Pairwise{0.5}}),
                  {10, 40, 120}, 3000);
}

TEST(AgentsSameLaw, SmithOnAn8TaskCongestionGameThinned) {
  const Index n = 8;
  Scenario s = testing::paper_fig1(400, 12.0);
  s.name = "congestion-thinned-8";
  const Vector index = Vector::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  s.game = Game::congestion(0.1 * index.array().cos().abs(), 1.0 + 0.2 * index.array(), 2.0);
  s.populations[0].protocol = Protocol{Smith{0.1}};
  s.populations[0].delays = Delays::abs_diff(n, 0.2);
  s.populations[0].x0 = Vector::Zero(n);
  s.populations[0].x0[0] = 0.6;
  s.populations[0].x0[n - 1] = 0.4;
  expect_same_law(s, {10, 40, 120}, 3000);
}

// Many strategies on games whose count changes move few payoffs: the exact simulator takes
// its incremental rates (GainTreeRates, O(log n) per event), the reference does not.
Scenario cyclic56(const std::string& name, Protocol protocol) {
  const Index n = 56;
  Matrix A = Matrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    A(i, (i + 1) % n) = -1.0;
    A(i, (i + n - 1) % n) = 2.0;
  }
  Scenario s = testing::paper_fig1(60, 20.0);
  s.name = name;
  s.game = Game::matrix(A, Vector::Zero(n));
  s.populations[0].protocol = std::move(protocol);
  s.populations[0].delays = Delays::abs_diff(n, 0.25);
  s.populations[0].delays.d(3, 4) = 0.0;  // 4 -> 5 joins at once
  s.populations[0].x0 = Vector::Zero(n);
  for (Index i = 0; i < n; ++i)
    s.populations[0].x0[i] = 1.0 + 0.8 * std::sin(1.7 * static_cast<double>(i));
  s.populations[0].x0 /= s.populations[0].x0.sum();
  EXPECT_TRUE(exact_detail::moves_few_payoffs(std::get<LinearGame>(s.game.model())));
  return s;
}

// rho at the admissible bounds' order: 1 / 56 for Smith (a row sum reaches n at a vertex),
// 1 / 3 for pairwise (x-weighted gains at most 3).
TEST(AgentsSameLaw, SmithOn56StrategiesIncremental) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 56 strategies: half a minute in release, many under ASan "
                  "(the tree's memory use is covered there by gain_tree_test)";
#endif
  expect_same_law(cyclic56("smith-56", Protocol{Smith{0.017}}), {20, 80, 200}, 3000);
}

TEST(AgentsSameLaw, PairwiseOn56StrategiesIncremental) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 56 strategies: half a minute in release, many under ASan "
                  "(the tree's memory use is covered there by gain_tree_test)";
#endif
  expect_same_law(cyclic56("pairwise-56", Protocol{Pairwise{0.3}}), {20, 80, 200}, 3000);
}

TEST(AgentsSameLaw, SmithOnA56TaskCongestionGameIncremental) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 56 strategies: half a minute in release, many under ASan "
                  "(the tree's memory use is covered there by gain_tree_test)";
#endif
  const Index n = 56;
  Scenario s = testing::paper_fig1(60, 20.0);
  s.name = "congestion-56";
  Vector alpha(n), beta(n);
  for (Index i = 0; i < n; ++i) {
    alpha[i] = 0.01 * static_cast<double>(i);
    beta[i] = 1.0 + 0.2 * static_cast<double>(i % 3);
  }
  s.game = Game::congestion(alpha, beta, 2.0);
  s.populations[0].protocol = Protocol{Smith{0.009}};  // gaps up to 1.95, 55 of them
  s.populations[0].delays = Delays::abs_diff(n, 0.1);
  s.populations[0].x0 = Vector::Zero(n);
  s.populations[0].x0[0] = 0.7;
  s.populations[0].x0[n - 1] = 0.3;
  EXPECT_TRUE(exact_detail::moves_few_payoffs(std::get<CongestionGame>(s.game.model())));
  expect_same_law(s, {20, 80, 200}, 3000);
}

}  // namespace
}  // namespace popsim
