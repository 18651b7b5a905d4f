// Agents already in transit at t = 0 (initial.y) in every agent simulator: the counts by the
// largest remainder over x and y together, the trajectory's transit at t = 0, exact mass at
// every row, and (nobody switching) every agent arriving within its trip: by t = d_max the road
// is empty and the in-game counts are exactly the initial in-game plus in-transit counts.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "../paper_scenarios.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/analysis/problem_check.hpp"
#include "popsim/model/transit_residual.hpp"

namespace popsim {
namespace {

using Simulate = std::function<SimulationResult(const Scenario&, Engine&)>;

// Fig1 with 10% on the road at t = 0; `switching` false: the zero game instead, where every
// strategy pays the same and nobody ever switches (Smith's rates are all 0).
Scenario on_the_road(const TransitLaw& law, Count N, bool switching) {
  Scenario s = testing::paper_fig1(N, 4.0);
  if (!switching) s.game = Game::matrix(Matrix::Zero(3, 3), Vector::Zero(3));
  s.populations[0].delays.law = law;
  s.populations[0].x0 = Eigen::Vector3d(0.5, 0.25, 0.15);
  s.populations[0].y0 = Eigen::Vector3d(0.04, 0.02, 0.04);
  s.agents.tau = 0.01;
  return s;
}

struct Method {
  std::string name;
  Simulate simulate;
};

std::vector<Method> methods() {
  return {
      {"exact", [](const Scenario& s, Engine& e) { return simulate_exact(s, s.agents, e); }},
      {"reference",
       [](const Scenario& s, Engine& e) { return simulate_reference(s, s.agents, e); }},
      {"tau-leap", [](const Scenario& s, Engine& e) { return simulate_tau_leap(s, s.agents, e); }},
  };
}

TEST(InitialTransitCounts, LargestRemainderOverXAndYTogether) {
  Scenario s = on_the_road(TransitLaw::fixed(), 7, true);
  s.populations[0].x0 = Eigen::Vector3d(0.5, 0.2, 0.1);
  s.populations[0].y0 = Eigen::Vector3d(0.1, 0.1, 0.0);
  // 7 x (0.5, 0.2, 0.1 | 0.1, 0.1, 0) = (3.5, 1.4, 0.7 | 0.7, 0.7, 0): floors (3, 1, 0 | 0, 0, 0),
  // the 3 missing to the largest parts 0.7 (x_2, y_0, y_1, in that order), none to 0.5.
  const InitialCounts c = initial_agent_counts(s, 7);
  EXPECT_EQ(c.in_game, (CountVector(3) << 3, 1, 1).finished());
  EXPECT_EQ(c.in_transit, (CountVector(3) << 1, 1, 0).finished());
  // Without initial.y: initial_counts of x, as before.
  s.populations[0].y0 = Vector();
  EXPECT_EQ(initial_agent_counts(s, 7).in_game, initial_counts(s.populations[0].x0, 7));
  EXPECT_EQ(initial_agent_counts(s, 7).in_transit, CountVector::Zero(3));
}

TEST(InitialTransit, EveryMethodConservesMassAndShowsTheTransitAtTimeZero) {
  const Count N = 10000;
  const auto n = static_cast<double>(N);
  for (const TransitLaw& law :
       {TransitLaw::fixed(), TransitLaw::lognormal(0.8), TransitLaw::erlang(3)}) {
    const Scenario s = on_the_road(law, N, true);
    const InitialCounts counts = initial_agent_counts(s, N);
    for (const Method& m : methods()) {
      Engine rng = stream(5, 0);
      const SimulationResult result = m.simulate(s, rng);
      const std::string what = m.name + " with " + law.describe();
      for (Index i = 0; i < 3; ++i) {
        EXPECT_EQ(result.path.y(0)[i], static_cast<double>(counts.in_transit[i]) / n) << what;
        EXPECT_EQ(result.path.x(0)[i], static_cast<double>(counts.in_game[i]) / n) << what;
      }
      for (Index r = 0; r < result.path.rows(); ++r) {
        const double agents = std::round((result.path.x(r).sum() + result.path.y(r).sum()) * n);
        ASSERT_EQ(agents, n) << what << " at t = " << result.path.time(r);
      }
    }
  }
}

TEST(InitialTransit, NobodyRevisingEveryoneArrivesWithinTheTrip) {
  // Nobody switches: the only events are arrivals. Fixed delays end by d_max = 2 (uniform residual
  // on (0, d]); at t = 1 those on the moves of delay 1 have all arrived, of delay 2 about half.
  const Count N = 10000;
  const auto n = static_cast<double>(N);
  const Scenario s = on_the_road(TransitLaw::fixed(), N, false);
  const InitialCounts counts = initial_agent_counts(s, N);
  for (const Method& m : methods()) {
    Engine rng = stream(9, 0);
    const SimulationResult result = m.simulate(s, rng);
    const Index at_two = 20;  // output step 0.1
    ASSERT_NEAR(result.path.time(at_two), 2.0, 1e-12);
    EXPECT_EQ(result.path.y(at_two).sum(), 0.0) << m.name;
    for (Index i = 0; i < 3; ++i)
      EXPECT_EQ(std::round(result.path.x(at_two)[i] * n),
                static_cast<double>(counts.in_game[i] + counts.in_transit[i]))
          << m.name;
    // At t = 1: into 1 everything has arrived (both moves have d = 1); into 0 and 2 the
    // d = 2 half is half-way: a quarter of y_0 (y_2) is still on the road, Binomial(200, 1/2)
    // per move, so within 5 standard deviations (5 * sqrt(200/4) ~ 35 agents) of 100.
    const Index at_one = 10;
    EXPECT_EQ(result.path.y(at_one)[1], 0.0) << m.name;
    for (const Index i : {0, 2})
      EXPECT_NEAR(result.path.y(at_one)[i] * n, static_cast<double>(counts.in_transit[i]) / 4.0,
                  36.0)
          << m.name;
  }
}

// initial.y_arrival: nobody switching, the travellers to i all join i at t_a(i) and no other
// time, in every simulator: every row before t_a shows exactly the initial counts on the road
// to i, every row after it none and x_i = in game + in transit. The times 1.55, 0.55, 0.95 lie
// between output rows (step 0.1; an arrival exactly on a row would test only the driver's
// tie rule); 0.55 is a multiple of tau = 0.01, where tau-leaping is exact too (its slot joins at
// the end of the step that contains the time). 1.55 into 0 exceeds the move 1 -> 0 (d = 1):
// only 2 -> 0 takes those agents.
TEST(InitialTransitArrival, TheTravellersJoinAtTheirTimeExactly) {
  const Count N = 10000;
  const auto n = static_cast<double>(N);
  const Vector arrival = Eigen::Vector3d(1.55, 0.55, 0.95);
  for (const TransitLaw& law : {TransitLaw::fixed(), TransitLaw::erlang(3)}) {
    Scenario s = on_the_road(law, N, false);
    s.populations[0].y_arrival = arrival;
    const InitialCounts counts = initial_agent_counts(s, N);
    for (const Method& m : methods()) {
      Engine rng = stream(11, 0);
      const SimulationResult result = m.simulate(s, rng);
      const std::string what = m.name + " with " + law.describe();
      for (Index r = 0; r < result.path.rows(); ++r) {
        const double t = result.path.time(r);
        for (Index i = 0; i < 3; ++i) {
          const bool arrived = t > arrival[i];
          const auto on_road = static_cast<double>(arrived ? 0 : counts.in_transit[i]);
          const auto in_game =
              static_cast<double>(counts.in_game[i] + (arrived ? counts.in_transit[i] : 0));
          ASSERT_EQ(std::round(result.path.y(r)[i] * n), on_road) << what << " at t = " << t;
          ASSERT_EQ(std::round(result.path.x(r)[i] * n), in_game) << what << " at t = " << t;
        }
      }
    }
  }
}

// With switching, fixed delays and the arrival times at the moves' full length (t_a = d: every
// departure after t = 0 on that move arrives later, so the FIFO stays in order): the mass is
// exact in every row, in every simulator.
TEST(InitialTransitArrival, SwitchingConservesMassWithArrivalsAtTheTripsEnd) {
  const Count N = 10000;
  const auto n = static_cast<double>(N);
  Scenario s = on_the_road(TransitLaw::fixed(), N, true);
  s.populations[0].y_arrival = Eigen::Vector3d(2.0, 1.0, 2.0);
  for (const Method& m : methods()) {
    Engine rng = stream(13, 0);
    const SimulationResult result = m.simulate(s, rng);
    for (Index r = 0; r < result.path.rows(); ++r)
      ASSERT_EQ(std::round((result.path.x(r).sum() + result.path.y(r).sum()) * n), n)
          << m.name << " at t = " << result.path.time(r);
  }
}

TEST(InitialTransitArrival, ArrivalOriginsAreTheMovesThatReachThatFar) {
  const Delays d = Delays::abs_diff(3, 1.0);
  EXPECT_EQ(arrival_origins(d, 0, 1.0), (std::vector<Index>{1, 2}));
  EXPECT_EQ(arrival_origins(d, 0, 1.5), (std::vector<Index>{2}));
  EXPECT_TRUE(arrival_origins(d, 0, 2.5).empty());
  EXPECT_EQ(longest_reach_into(d, 0), 2.0);
  EXPECT_EQ(longest_reach_into(d, 1), 1.0);
}

TEST(InitialTransit, PredictiveRefusesAgentsOnTheRoad) {
  Scenario s = on_the_road(TransitLaw::fixed(), 1000, true);
  s.populations[0].rate = PredictiveSpec{};
  Violations out;
  check_problem(s, out);
  ASSERT_FALSE(out.empty());
  bool named = false;
  for (const Violation& v : out) named = named || v.key == "initial.y";
  EXPECT_TRUE(named);
  // The same with arrival times given.
  s.populations[0].y_arrival = Eigen::Vector3d(1.0, 1.0, 1.0);
  out.clear();
  check_problem(s, out);
  named = false;
  for (const Violation& v : out)
    named =
        named || (v.key == "initial.y" && v.message.find("initial.y_arrival") != std::string::npos);
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace popsim
