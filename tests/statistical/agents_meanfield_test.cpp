// Large N follows the mean field: for the paper's fig1 with N = 10^5 the exact simulator's
// in-game shares stay within 0.02 of the mean-field solution (solve_meanfield) over t <= 30,
// sup over the rows and the strategies. The fluctuations are of order N^(-1/2) = 0.003 times a
// growth factor along the oscillation (seeds 1..10 give sup errors 0.003 to 0.007); 0.02 leaves
// room for that but not for a wrong rate, delay or protocol, which move the path by O(0.1)
// within a period.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim {
namespace {

double sup_distance(const Trajectory& a, const Trajectory& b) {
  double sup = 0.0;
  for (Index r = 0; r < a.rows(); ++r) sup = std::max(sup, (a.x(r) - b.x(r)).cwiseAbs().maxCoeff());
  return sup;
}

// The least-squares slope of log(mean sup error against the mean field) on log N over
// N = 500, 2000, 8000, 24 replicates each from master seed `seed`.
double convergence_slope(const Scenario& s, std::uint64_t seed) {
  const MeanfieldResult meanfield = solve_meanfield(s);
  std::vector<double> log_n, log_error;
  for (Count N : {500, 2000, 8000}) {
    AgentSpec agents = s.agents;
    agents.N = N;
    const ReplicateStore store = run_ensemble(
        24, 2, seed, [&](Engine& engine, int) { return simulate_exact(s, agents, engine).path; });
    double mean = 0.0;
    for (int r = 0; r < 24; ++r) mean += sup_error(store, r, meanfield.path) / 24.0;
    log_n.push_back(std::log(static_cast<double>(N)));
    log_error.push_back(std::log(mean));
  }
  return least_squares_slope(log_n, log_error);
}

TEST(AgentsMeanField, Fig1WithTenToTheFiveAgentsFollowsTheMeanField) {
  const Scenario s = testing::paper_fig1(100000, 30.0);
  const MeanfieldResult meanfield = solve_meanfield(s);
  Engine rng = stream(1, 0);
  const SimulationResult agents = simulate_exact(s, s.agents, rng);
  ASSERT_EQ(agents.path.rows(), 301);
  ASSERT_EQ(meanfield.path.rows(), agents.path.rows());
  for (Index r = 0; r < agents.path.rows(); ++r)
    ASSERT_EQ(agents.path.time(r), meanfield.path.time(r));
  const double sup = sup_distance(agents.path, meanfield.path);
  ::testing::Test::RecordProperty("sup_error", std::to_string(sup));
  EXPECT_LT(sup, 0.02);
  // The transit shares follow too (same tolerance, same reason).
  double sup_y = 0.0;
  for (Index r = 0; r < agents.path.rows(); ++r)
    sup_y = std::max(sup_y, (agents.path.y(r) - meanfield.path.y(r)).cwiseAbs().maxCoeff());
  EXPECT_LT(sup_y, 0.02);
}

// A wrong model is caught: the same comparison with rho 20% off fails by a wide margin, so the
// test above has power.
TEST(AgentsMeanField, AWrongRevisionScaleIsFarOff) {
  Scenario s = testing::paper_fig1(100000, 30.0);
  const MeanfieldResult meanfield = solve_meanfield(s);
  s.populations[0].protocol = Protocol{Smith{0.3}};
  Engine rng = stream(1, 0);
  EXPECT_GT(sup_distance(simulate_exact(s, s.agents, rng).path, meanfield.path), 0.05);
}

// With random transit times (lognormal, cv 0.5) the exact simulator's heap of arrivals follows
// the quadrature mean field at rate N^(-1/2): the least-squares slope of log(mean sup error)
// on log N over N = 500, 2000, 8000 (24 replicates each) lies within 0.15 of -1/2, as the
// populations' test (the slope's sampling error is a few hundredths; a wrong law gives an error
// that stops shrinking, slope near 0).
TEST(AgentsMeanField, LognormalTransitTimesConvergeAtRateOneOverRootN) {
  Scenario s = testing::paper_fig1(1000, 10.0);
  s.populations[0].delays.law = TransitLaw::lognormal(0.5);
  const double slope = convergence_slope(s, 7);
  ::testing::Test::RecordProperty("slope", std::to_string(slope));
  EXPECT_NEAR(slope, -0.5, 0.15);
}

// Agents already on the road at t = 0 (initial.y = 10%, Erlang(4) trips: the mean field's
// chains start with their stages equally full, the agents draw the same residual) converge to
// the mean field at rate N^(-1/2), as above: the slope of log(mean sup error) on log N within
// 0.15 of -1/2. A wrong residual (say uniform over the mean, or all arriving at once) shifts
// the arrivals by O(0.01) whatever N, and the slope flattens.
TEST(AgentsMeanField, AgentsStartedOnTheRoadConvergeAtRateOneOverRootN) {
  Scenario s = testing::paper_fig1(1000, 10.0);
  s.populations[0].delays.law = TransitLaw::erlang(4);
  s.populations[0].x0 = Eigen::Vector3d(0.5, 0.25, 0.15);
  s.populations[0].y0 = Eigen::Vector3d(0.04, 0.02, 0.04);
  const double slope = convergence_slope(s, 11);
  ::testing::Test::RecordProperty("slope", std::to_string(slope));
  EXPECT_NEAR(slope, -0.5, 0.15);
}

}  // namespace
}  // namespace popsim
