// Self-convergence of the mean-field solver over t <= 100 on the paper's figure 1 (delays on
// the step grid) and on a 4-strategy matrix game whose delays are on no step grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "popsim/meanfield/solver.hpp"
#include "test_scenarios.hpp"

namespace popsim {
namespace {

struct Convergence {
  std::vector<double> steps;
  std::vector<Trajectory> paths;
};

Convergence solve_halving(const Scenario& s, double coarsest, int count) {
  Convergence c;
  for (int k = 0; k < count; ++k) {
    c.steps.push_back(coarsest / std::pow(2.0, k));
    c.paths.push_back(testing::solve_with_step(s, c.steps.back()).path);
  }
  return c;
}

// Observed order from steps h, h/2, h/4: log2(|u_h - u_h/2| / |u_h/2 - u_h/4|).
double observed_order(const Convergence& c, std::size_t first) {
  const double coarse = testing::max_difference(c.paths[first], c.paths[first + 1]);
  const double fine = testing::max_difference(c.paths[first + 1], c.paths[first + 2]);
  return std::log2(coarse / fine);
}

void check_convergence(const Scenario& s) {
  // Steps 0.04, 0.02, ..., 0.00125; the finest is the reference.
  const Convergence c = solve_halving(s, 0.04, 6);
  const Trajectory& reference = c.paths.back();
  ASSERT_EQ(reference.time(reference.rows() - 1), 100.0);
  const double error_default = testing::max_difference(c.paths[2], reference);  // h = 0.01
  const double error_quarter = testing::max_difference(c.paths[4], reference);  // h = 0.0025
  const double order[3] = {observed_order(c, 0), observed_order(c, 1), observed_order(c, 2)};
  std::printf(
      "%s: observed order %.2f (h = 0.04, 0.02, 0.01), %.2f (0.02, 0.01, 0.005), %.2f "
      "(0.01, 0.005, 0.0025); error %.2e at h = 0.01, %.2e at h = 0.0025\n",
      s.name.c_str(), order[0], order[1], order[2], error_default, error_quarter);
  ::testing::Test::RecordProperty("observed_order", std::to_string(order[1]));
  EXPECT_LE(error_default, 1e-6);
  EXPECT_LE(error_quarter, 1e-8);
  // Classical RK4 with every breakpoint and kink landed on is fourth order. The triple around
  // the default step is asymptotic; at h = 0.04 the breakpoints (up to 3 delay sums after
  // every kink) cut many steps short, and below h = 0.005 the differences are rounding
  // (3e-14), so neither end says much about the order.
  EXPECT_GE(order[1], 3.5);
}

TEST(MeanfieldAccuracy, Fig1SelfConvergence) {
  check_convergence(testing::paper_scenario(1.0, 100.0));
}

TEST(MeanfieldAccuracy, FourStrategyNonGridDelaysSelfConvergence) {
  check_convergence(testing::four_strategy_nongrid(100.0));
}

}  // namespace
}  // namespace popsim
