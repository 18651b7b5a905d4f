// ExactEngine's thinning against a bound (rate_bound.hpp) step by step: a rejected candidate
// is a null revision (not an event) that changes no count, no agent in transit and no event
// counter; the events are the switches and arrivals; and what the engine reports as its rate
// is the exact one, whatever bound was in force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

// n-strategy cyclic rock-paper-scissors (no absorbing state: the switches go on).
LinearGame dense_game(Index n) {
  Matrix A = Matrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    A(i, (i + 1) % n) = -1.0;
    A(i, (i + n - 1) % n) = 2.0;
  }
  return {A, Vector::Zero(n)};
}

// Smith's exact total rate lambda rho sum_i c_i sum_j [p_j - p_i]_+ from the counts.
double smith_rate(double lambda, double rho, const LinearGame& game, const CountVector& c,
                  Count population) {
  const Vector p = game.A * (c.cast<double>() / static_cast<double>(population));
  double total = 0.0;
  for (Index i = 0; i < c.size(); ++i)
    for (Index j = 0; j < c.size(); ++j)
      total += static_cast<double>(c[i]) * std::max(p[j] - p[i], 0.0);
  return lambda * rho * total;
}

template <class Rates>
void expect_rejections_change_nothing(Rates rates, Index n) {
  const LinearGame game = dense_game(n);
  CountVector initial(n);
  for (Index i = 0; i < n; ++i)  // uneven (equal counts are a rest point of the cyclic game)
    initial[i] = static_cast<Count>(1000.0 * (1.0 + 0.5 * std::sin(static_cast<double>(i))));
  const Count population = initial.sum();
  Engine rng = stream(99, static_cast<std::uint64_t>(n));
  ExactEngine<LinearPayoffs, Rates> sim(LinearPayoffs(game, population), std::move(rates),
                                        Delays::abs_diff(n, 0.3), initial, 1.0, rng);
  std::uint64_t switch_events = 0, arrival_events = 0, null_events = 0;
  for (int step = 0; step < 400000; ++step) {
    const CountVector counts = sim.counts();
    const Count in_transit = sim.in_transit();
    const std::uint64_t switches = sim.switches(), arrivals = sim.arrivals();
    const std::uint64_t rejections = sim.rejections();
    const Time before = sim.time();
    const AgentEvent event = sim.advance(std::numeric_limits<double>::infinity());
    if (event == AgentEvent::kNone) break;  // rate 0 for good (pairwise: one strategy left)
    EXPECT_GE(sim.time(), before);
    switch_events += event == AgentEvent::kSwitch ? 1 : 0;
    arrival_events += event == AgentEvent::kArrival ? 1 : 0;
    null_events += event == AgentEvent::kNullRevision ? 1 : 0;
    if (sim.rejections() != rejections) {
      ASSERT_EQ(sim.rejections(), rejections + 1);
      EXPECT_EQ(event, AgentEvent::kNullRevision);
      EXPECT_FALSE(counts_as_event(event));
      EXPECT_EQ(sim.counts(), counts);
      EXPECT_EQ(sim.in_transit(), in_transit);
      EXPECT_EQ(sim.switches(), switches);
      EXPECT_EQ(sim.arrivals(), arrivals);
    }
    ASSERT_TRUE(sim.conserved());
  }
  // Every null revision is a rejection (no move of this game is forbidden), and there were
  // some: the bound was in force.
  EXPECT_EQ(null_events, sim.rejections());
  EXPECT_GT(sim.rejections(), 0u);
  EXPECT_EQ(switch_events, sim.switches());
  EXPECT_EQ(arrival_events, sim.arrivals());
  // The reported rate is the exact one.
  if constexpr (kGainTotalOf<Rates> == GainTotal::kSmith) {
    const double exact = smith_rate(1.0, 0.05, game, sim.counts(), population);
    EXPECT_NEAR(sim.switch_rate(), exact, 1e-9 * exact);
  }
}

TEST(Thinning, RejectedCandidatesAreNoEventsAndChangeNothingSmithKernels) {
  expect_rejections_change_nothing(make_rate_kernel(Smith{0.05}, 10), 10);
}

TEST(Thinning, RejectedCandidatesAreNoEventsAndChangeNothingPairwiseKernels) {
  expect_rejections_change_nothing(make_rate_kernel(Pairwise{0.5}, 6), 6);
}

TEST(Thinning, RejectedCandidatesAreNoEventsAndChangeNothingGapRates) {
  expect_rejections_change_nothing(make_gap_rates(Smith{0.05}, 20), 20);
}

}  // namespace
}  // namespace popsim
