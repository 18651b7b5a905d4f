// Forbidden moves: with every move out of strategy 0 forbidden, nobody ever leaves it, in the
// mean field and in every agent simulator, so its share in the game never decreases (and it
// does decrease when the moves are allowed: the test can fail).
#include <gtest/gtest.h>

#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/core/random.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

Problem rps_leaving_zero(bool forbid) {
  Problem problem;
  problem.time.horizon = 10.0;
  problem.time.output_step = 0.1;
  Population& p = problem.populations.front();
  p.x0 = Eigen::Vector3d(0.6, 0.1, 0.3);
  if (forbid) {
    p.delays.forbid(0, 1);
    p.delays.forbid(0, 2);
  }
  return problem;
}

// The largest decrease of x_0 between consecutive output rows.
double largest_drop(const Trajectory& path) {
  double drop = 0.0;
  for (Index r = 1; r < path.rows(); ++r) drop = std::max(drop, path.x(r - 1)[0] - path.x(r)[0]);
  return drop;
}

// The in-game plus in-transit mass of the last row.
double final_mass(const Trajectory& path) {
  return path.x(path.rows() - 1).sum() + path.y(path.rows() - 1).sum();
}

TEST(ForbiddenMoves, MeanFieldNeverLeavesStrategyZero) {
  EXPECT_GT(largest_drop(solve_meanfield(rps_leaving_zero(false), MeanfieldSpec{}).path), 1e-3);
  const Trajectory path = solve_meanfield(rps_leaving_zero(true), MeanfieldSpec{}).path;
  EXPECT_LT(largest_drop(path), 1e-12);
  EXPECT_NEAR(final_mass(path), 1.0, 1e-12);
}

TEST(ForbiddenMoves, AgentSimulatorsNeverLeaveStrategyZero) {
  AgentSpec agents;
  agents.N = 20000;
  for (const AgentMethod method : {AgentMethod::kExact, AgentMethod::kTauLeap}) {
    agents.method = method;
    Engine allowed_rng = stream(11, 0), forbidden_rng = stream(11, 0);
    EXPECT_GT(largest_drop(simulate_agents(rps_leaving_zero(false), agents, allowed_rng).path),
              1e-3);
    const Trajectory path = simulate_agents(rps_leaving_zero(true), agents, forbidden_rng).path;
    EXPECT_EQ(largest_drop(path), 0.0) << method_name(method);
    EXPECT_NEAR(final_mass(path), 1.0, 1e-12) << method_name(method);
  }
  agents.method = AgentMethod::kExact;
  Engine reference_rng = stream(11, 1);
  const Trajectory path = simulate_reference(rps_leaving_zero(true), agents, reference_rng).path;
  EXPECT_EQ(largest_drop(path), 0.0);
}

}  // namespace
}  // namespace popsim
