// The tau-leap simulator's bias in tau, measured against the mean field where the noise is
// negligible (N = 10^12: sampling noise ~ N^(-1/2) = 1e-6 on the shares), for both schemes, and
// N = 10^9 within 1e-3 of the mean field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/run.hpp"

namespace popsim {
namespace {

// Sup over the rows and strategies of |x - x_mf| and |y_to - y_to_mf|.
double sup_error(const Trajectory& agents, const Trajectory& meanfield) {
  EXPECT_EQ(agents.rows(), meanfield.rows());
  double sup = 0.0;
  for (Index r = 0; r < std::min(agents.rows(), meanfield.rows()); ++r) {
    EXPECT_EQ(agents.time(r), meanfield.time(r));
    sup = std::max(sup, (agents.x(r) - meanfield.x(r)).cwiseAbs().maxCoeff());
    sup = std::max(sup, (agents.y(r) - meanfield.y(r)).cwiseAbs().maxCoeff());
  }
  return sup;
}

Scenario fig1_tau_leap(Count population, double tau, double output_step) {
  Scenario s = testing::paper_fig1(population, 30.0);
  s.agents.method = AgentMethod::kTauLeap;
  s.agents.tau = tau;
  s.time.output_step = output_step;
  s.agents.control_step = output_step;  // lambda is fixed: the control step is immaterial
  return s;
}

// The mean field at a tenth of the default step: its own error (~1e-12 at the default step)
// is nothing next to the biases measured here.
Trajectory fine_meanfield(const Scenario& s) {
  Scenario fine = s;
  fine.meanfield.step = 0.001;
  return solve_meanfield(fine).path;
}

// The least-squares slope of log error on log tau: the observed order.
double observed_order(const std::vector<double>& taus, TauLeapScheme scheme, std::uint64_t seed) {
  const Trajectory meanfield = fine_meanfield(fig1_tau_leap(1, taus.front(), 0.2));
  std::vector<double> log_tau, log_error;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    Scenario s = fig1_tau_leap(1'000'000'000'000, taus[k], 0.2);
    s.agents.scheme = scheme;
    Engine rng = stream(seed, k);
    const double error = sup_error(simulate_tau_leap(s, s.agents, rng).path, meanfield);
    ::testing::Test::RecordProperty("error_tau_" + std::to_string(taus[k]), std::to_string(error));
    log_tau.push_back(std::log(taus[k]));
    log_error.push_back(std::log(error));
    if (k > 0) {
      EXPECT_LT(log_error[k], log_error[k - 1]) << taus[k];
    }
  }
  const double size = static_cast<double>(taus.size());
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    mean_x += log_tau[k] / size;
    mean_y += log_error[k] / size;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    sxy += (log_tau[k] - mean_x) * (log_error[k] - mean_y);
    sxx += (log_tau[k] - mean_x) * (log_tau[k] - mean_x);
  }
  const double order = sxy / sxx;
  ::testing::Test::RecordProperty("order", std::to_string(order));
  return order;
}

// The first-order scheme over fig1's horizon t <= 30 with tau = 0.04, 0.02, 0.01, 0.005 halves
// its error with tau (measured when written: 1.87e-2, 9.27e-3, 4.61e-3, 2.30e-3, order 1.01;
// order 1.008; the bias is about 0.47 tau). Band [0.8, 1.25]: room for the higher-order terms, but
// a scheme of order 1/2 (noise-dominated) or 2 fails.
TEST(TauLeapMeanField, FirstOrderSchemeHasBiasOfOrderOne) {
  const double order = observed_order({0.04, 0.02, 0.01, 0.005}, TauLeapScheme::kFirstOrder, 11);
  EXPECT_GE(order, 0.8);
  EXPECT_LE(order, 1.25);
}

// Midpoint leaping (the default) with tau = 0.1, 0.05, 0.025, 0.0125 (measured when written:
// 3.50e-4, 9.5e-5, 2.1e-5, 6e-6, order 1.99; the smallest is 6 times the noise floor of
// 1e-6). Band [1.7, 2.7]: a first-order scheme (or a midpoint that lost its arrivals) fails.
TEST(TauLeapMeanField, MidpointSchemeHasBiasOfOrderTwo) {
  const double order = observed_order({0.1, 0.05, 0.025, 0.0125}, TauLeapScheme::kMidpoint, 12);
  EXPECT_GE(order, 1.7);
  EXPECT_LE(order, 2.7);
}

// Issue 11's acceptance: N = 10^9 stays within 1e-3 of the mean field over t <= 30 (sup over
// x and y, rows every 0.1). Midpoint at tau = 0.05: measured 1.2e-4 when written (noise
// ~3e-5, bias ~1e-4). The first-order scheme needs tau = 0.002 for this (9.5e-4: too close to
// the bound for a test; see docs/scenario.md).
TEST(TauLeapMeanField, TenToTheNineAgentsStayWithinOneThousandth) {
  Scenario s = fig1_tau_leap(1'000'000'000, 0.05, 0.1);
  Engine rng = stream(1, 0);
  const double error = sup_error(simulate_tau_leap(s, s.agents, rng).path, fine_meanfield(s));
  ::testing::Test::RecordProperty("sup_error", std::to_string(error));
  EXPECT_LT(error, 1e-3);
}

// Random transit times: the departures of a leap split over the discretised law (multinomial).
// N = 10^12 at tau = 0.02 (midpoint) against the quadrature mean field at its default step
// (its own error, ~2e-5, is small next to the bound), lognormal delays of cv 0.5 and a uniform
// pair: within 1e-3, the bound of the fixed-delay case at N = 10^9.
TEST(TauLeapMeanField, RandomTransitTimesFollowTheMeanField) {
  Scenario s = fig1_tau_leap(1'000'000'000'000, 0.02, 0.1);
  s.populations[0].delays.law = TransitLaw::lognormal(0.5);
  s.populations[0].delays.pair_laws.push_back({2, 0, TransitLaw::uniform(0.5)});
  const Trajectory meanfield = solve_meanfield(s).path;
  Engine rng = stream(3, 0);
  const double error = sup_error(simulate_tau_leap(s, s.agents, rng).path, meanfield);
  ::testing::Test::RecordProperty("sup_error", std::to_string(error));
  EXPECT_LT(error, 1e-3);
  // The laws matter: fixed delays of the same means are farther off than that.
  Scenario fixed = s;
  fixed.populations[0].delays = Delays::abs_diff(3, 1.0);
  EXPECT_GT(sup_error(solve_meanfield(fixed).path, meanfield), 1e-2);
}

}  // namespace
}  // namespace popsim
