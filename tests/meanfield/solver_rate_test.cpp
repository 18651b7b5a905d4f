// The rate policy in the loop of the mean-field solver: arrivals carry the rate in force at
// their departure, Algorithm 1 is checked after every step and its updates are recorded.
#include <gtest/gtest.h>

#include <cmath>

#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"
#include "test_scenarios.hpp"

namespace popsim {
namespace {

// Two strategies with constant payoffs (0, 1): only 1 -> 2 switches, phi = lambda x1 rho, so
// x1 is a piecewise exponential and everything that left by time u - d has arrived by u.
// Algorithm 1 with M = 1, B = 0 gives f = rho / 2 and the update lambda = x1 / 4 (rho = 1/2):
// the rate drops at t = 2 d_max = 2 while agents that left at rate 1 are still travelling.
Scenario constant_payoff_scenario() {
  Scenario s;
  s.name = "constant_payoff";
  Vector c(2);
  c << 0.0, 1.0;
  s.game = Game::matrix(Matrix::Zero(2, 2), c);
  s.populations[0].protocol = Protocol{Smith{0.5}};
  s.populations[0].delays = Delays::uniform(2, 1.0);
  s.populations[0].x0 = Vector(2);
  s.populations[0].x0 << 0.8, 0.2;
  s.populations[0].rate = Algorithm1Spec{.lambda = 1.0, .M = 1.0, .B = 0.0};
  s.time.horizon = 30.0;
  return s;
}

TEST(MeanfieldRates, ArrivalsCarryTheRateInForceAtDeparture) {
  const Scenario s = constant_payoff_scenario();
  const MeanfieldResult r = solve_meanfield(s);
  const auto& updates = r.lambda_updates;
  ASSERT_GE(updates.size(), 3u);
  // x1 in closed form from the recorded rate sequence.
  auto x1 = [&](double t) {
    double x = 0.8, from = 0.0;
    for (std::size_t k = 0; k < updates.size() && updates[k].t < t; ++k) {
      const double until = k + 1 < updates.size() ? std::min(t, updates[k + 1].t) : t;
      x *= std::exp(-0.5 * updates[k].lambda * (until - from));
      from = until;
    }
    return x;
  };
  EXPECT_DOUBLE_EQ(updates[1].t, 2.0);
  EXPECT_NEAR(updates[1].lambda, x1(2.0) / 4.0, 1e-12);
  for (Index row = 0; row < r.path.rows(); ++row) {
    const double t = r.path.time(row);
    const double departed_before = 0.8 - x1(std::max(0.0, t - 1.0));
    EXPECT_NEAR(r.path.x(row)[0], x1(t), 1e-11) << t;
    EXPECT_NEAR(r.path.x(row)[1], 0.2 + departed_before, 1e-11) << t;
    EXPECT_NEAR(r.path.y(row)[1], (0.8 - x1(t)) - departed_before, 1e-11) << t;
  }
}

// The rate column shows the rate in force: the last update at or before the row's time.
TEST(MeanfieldRates, UpdatesAreRecordedAndInForceFromTheirTime) {
  const Scenario s = constant_payoff_scenario();
  const MeanfieldResult r = solve_meanfield(s);
  const auto& updates = r.lambda_updates;
  EXPECT_EQ(updates.front().t, 0.0);
  EXPECT_EQ(updates.front().lambda, 1.0);
  for (std::size_t k = 1; k < updates.size(); ++k) {
    EXPECT_GE(updates[k].t, updates[k - 1].t + 2.0 - 1e-12);  // t >= t_k + 2 d_max
    EXPECT_LT(updates[k].lambda, updates[k - 1].lambda);
  }
  for (Index row = 0; row < r.path.rows(); ++row) {
    double in_force = updates.front().lambda;
    for (const RateUpdate& u : updates)
      if (u.t <= r.path.time(row) + 1e-12) in_force = u.lambda;
    EXPECT_EQ(r.path.lambda(row), in_force) << r.path.time(row);
  }
}

TEST(MeanfieldRates, FixedRateNeverChanges) {
  const MeanfieldResult r = solve_meanfield(testing::paper_scenario(0.5));
  ASSERT_EQ(r.lambda_updates.size(), 1u);
  EXPECT_EQ(r.lambda_updates[0].lambda, 0.5);
  for (Index row = 0; row < r.path.rows(); ++row) EXPECT_EQ(r.path.lambda(row), 0.5);
}

// Figure 3: the first update happens at the first allowed time, t = 2 d_max = 4, and its value
// is the paper's rule evaluated at that row's state (written out here from the definitions).
TEST(MeanfieldRates, Fig3FirstUpdateIsThePaperRuleAtThatRow) {
  const MeanfieldResult r = solve_meanfield(testing::paper_fig3());
  ASSERT_GE(r.lambda_updates.size(), 2u);
  const RateUpdate first = r.lambda_updates[1];
  EXPECT_DOUBLE_EQ(first.t, 4.0);
  const Index row = 40;
  ASSERT_EQ(r.path.time(row), 4.0);
  const Vector x = r.path.x(row);
  const double a = 1.0, b = 2.0, rho = 0.25;
  const Vector p =
      (Vector(3) << -a * x[1] + b * x[2], b * x[0] - a * x[2], -a * x[0] + b * x[1]).finished();
  auto plus = [](double v) { return v > 0.0 ? v : 0.0; };
  Vector grad(3), vbar(3);
  for (Index i = 0; i < 3; ++i) {
    grad[i] = 0.0;
    vbar[i] = 0.0;
    for (Index j = 0; j < 3; ++j) {
      grad[i] += rho / 2.0 * plus(p[j] - p[i]) * plus(p[j] - p[i]);
      vbar[i] += x[j] * rho * plus(p[i] - p[j]) - x[i] * rho * plus(p[j] - p[i]);
    }
  }
  const double B = std::sqrt(7.0);  // ||A||_2 of the rps matrix with a = 1, b = 2
  const double M = (1.0 + 2.0 * rho * B * std::sqrt(3.0)) * 3.0 * std::sqrt(22.0);
  const double f = M * (B * vbar.norm() + grad.norm());
  EXPECT_NEAR(first.lambda, -0.5 * grad.dot(vbar) / f, 1e-12 * first.lambda);
  EXPECT_EQ(r.path.lambda(row), first.lambda);
  EXPECT_EQ(r.path.lambda(row - 1), 1.0);
}

}  // namespace
}  // namespace popsim
