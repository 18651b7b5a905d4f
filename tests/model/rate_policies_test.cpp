// The rate policies on hand-checked cases. Two strategies, x = (1, 0) and
// p = (0, 1) with rho = 1 unless stated: S_bar = 1/2 * x_1 * 1 * (1 - 0)^2 = 0.5,
// grad S_bar = (1/2 (1 - 0)^2, 0) = (0.5, 0), V_bar = (x_2 [0 - 1]_+ - x_1 [1 - 0]_+,
// x_1 [1 - 0]_+ - x_2 [0 - 1]_+) = (-1, 1), grad S_bar . V_bar = -0.5.
#include <gtest/gtest.h>

#include <cmath>

#include "popsim/model/rate/policy.hpp"

namespace popsim {
namespace {

struct State {
  Vector x = Vector::Zero(2), p = Vector::Zero(2);
  State(double x1, double x2, double p1, double p2) {
    x << x1, x2;
    p << p1, p2;
  }
  Observation at(Time t, double transit = 0.0) const { return {t, x, p, transit}; }
};

TEST(StepDown, HalvesLambdaWhenStorageStalls) {
  RatePolicy policy(StepDown{.lambda0 = 1.0, .gamma = 0.5, .factor = 0.95, .period = 2.0});
  const State stuck(1.0, 0.0, 0.0, 1.0);        // S_bar = 0.5
  EXPECT_FALSE(policy.observe(stuck.at(0.0)));  // the reference S_ref = 0.5
  EXPECT_FALSE(policy.observe(stuck.at(1.0)));  // not due before t = 2
  EXPECT_TRUE(policy.observe(stuck.at(2.0)));   // 0.5 > 0.95 * 0.5: lambda = 0.5
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.5);
  // x = (0.5, 0.5): S_bar = 1/2 * 0.5 * 1 = 0.25 <= 0.95 * 0.5 = 0.475: progress, no change.
  const State better(0.5, 0.5, 0.0, 1.0);
  EXPECT_FALSE(policy.observe(better.at(4.0)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.5);
  EXPECT_TRUE(policy.observe(better.at(6.0)));  // 0.25 > 0.95 * 0.25: lambda = 0.25
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.25);
  ASSERT_EQ(policy.updates().size(), 3u);
  EXPECT_DOUBLE_EQ(policy.updates()[2].t, 6.0);
}

TEST(StepDown, NeverBelowLambdaMin) {
  RatePolicy policy(
      StepDown{.lambda0 = 1.0, .gamma = 0.5, .factor = 0.95, .period = 2.0, .lambda_min = 0.7});
  const State stuck(1.0, 0.0, 0.0, 1.0);
  policy.observe(stuck.at(0.0));
  EXPECT_TRUE(policy.observe(stuck.at(2.0)));  // max(0.5, 0.7) = 0.7
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.7);
  EXPECT_FALSE(policy.observe(stuck.at(4.0)));  // already at the floor
}

// x = (1, 0) and p = (0, g): S_bar = 1/2 g^2 (rho = 1).
State storage_of(double S) {
  return State(1.0, 0.0, 0.0, std::sqrt(2.0 * S));
}

TEST(StepDown, EquilibriumIsProgress) {
  // S_0 = 0.5, then 1e-13 (progress by the factor), then 2e-13: more than 0.95 * 1e-13, so no
  // progress by the factor, but at most 1e-12 S_0: an equilibrium up to rounding, where
  // lambda must not step down.
  RatePolicy policy(StepDown{.lambda0 = 1.0, .period = 2.0});
  EXPECT_FALSE(policy.observe(storage_of(0.5).at(0.0)));
  EXPECT_FALSE(policy.observe(storage_of(1e-13).at(2.0)));
  EXPECT_FALSE(policy.observe(storage_of(2e-13).at(4.0)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 1.0);
  // The same storage values relative to a small S_0 = 1e-3 (1e-12 S_0 = 1e-15): 2e-13 after
  // 1e-13 is a stall, and lambda halves. So the clause, not the factor, kept lambda above.
  RatePolicy small(StepDown{.lambda0 = 1.0, .period = 2.0});
  EXPECT_FALSE(small.observe(storage_of(1e-3).at(0.0)));
  EXPECT_FALSE(small.observe(storage_of(1e-13).at(2.0)));
  EXPECT_TRUE(small.observe(storage_of(2e-13).at(4.0)));
  EXPECT_DOUBLE_EQ(small.lambda(), 0.5);
}

TEST(TransitTarget, MultiplicativeControlTowardsAShrinkingTarget) {
  TransitTarget rule{.lambda0 = 1.0, .target = 0.01, .target_tau = 100.0, .period = 1.0};
  // target(t) = 0.01 / (1 + t / 100): target(100) = 0.005.
  EXPECT_DOUBLE_EQ(rule.target_at(100.0), 0.005);
  RatePolicy policy(rule);
  const State s(0.5, 0.5, 0.0, 0.0);
  EXPECT_FALSE(policy.observe(s.at(0.5, 0.5)));  // not due before t = 1
  // t = 1: 0.02 > target(1) = 0.0099: lambda = 0.5 * 1 = 0.5.
  EXPECT_TRUE(policy.observe(s.at(1.0, 0.02)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.5);
  EXPECT_FALSE(policy.observe(s.at(1.5, 0.02)));  // due again at t = 2
  // t = 2: 0.001 < target(2) / 2 = 0.0049: lambda = 1.1 * 0.5 = 0.55.
  EXPECT_TRUE(policy.observe(s.at(2.0, 0.001)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.55);
  // t = 3: target(3) = 0.00971, 0.006 lies between target / 2 and target: nothing.
  EXPECT_FALSE(policy.observe(s.at(3.0, 0.006)));
}

TEST(TransitTarget, NeverAboveLambdaZero) {
  RatePolicy policy(TransitTarget{.lambda0 = 1.0, .period = 1.0});
  const State s(0.5, 0.5, 0.0, 0.0);
  EXPECT_FALSE(policy.observe(s.at(1.0, 0.0)));  // min(1.1, 1) = 1: no change
  EXPECT_DOUBLE_EQ(policy.lambda(), 1.0);
}

TEST(PowerSchedule, StaircaseWithinResolution) {
  RatePolicy policy(PowerSchedule{.lambda0 = 1.0, .tau = 10.0, .power = 1.0, .resolution = 0.01});
  const State s(0.5, 0.5, 0.0, 0.0);
  // lambda(0.05) = 1 / 1.005 = 0.995: within 1% of 1, no change.
  EXPECT_FALSE(policy.observe(s.at(0.05)));
  // lambda(0.2) = 1 / 1.02 = 0.98039...: more than 1% away.
  EXPECT_TRUE(policy.observe(s.at(0.2)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 1.0 / 1.02);
  EXPECT_TRUE(policy.observe(s.at(10.0)));  // 1 / (1 + 1) = 0.5
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.5);
  // power 1/2: lambda(30) = 1 / sqrt(1 + 3) = 0.5.
  EXPECT_DOUBLE_EQ((PowerSchedule{.lambda0 = 1.0, .tau = 10.0, .power = 0.5}.at(30.0)), 0.5);
}

TEST(RateTable, PiecewiseConstantFromTheFirstObservationAtOrAfterEachRow) {
  const std::vector<std::pair<Time, double>> rows = {{0.0, 1.0}, {4.0, 0.2}, {10.0, 0.05}};
  RatePolicy policy(RateTable{.rows = rows});
  EXPECT_DOUBLE_EQ(policy.lambda(), 1.0);
  const State s(0.5, 0.5, 0.0, 0.0);
  EXPECT_FALSE(policy.observe(s.at(3.9)));
  EXPECT_TRUE(policy.observe(s.at(4.0)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.2);
  EXPECT_TRUE(policy.observe(s.at(12.0)));
  EXPECT_DOUBLE_EQ(policy.lambda(), 0.05);
  EXPECT_FALSE(policy.observe(s.at(20.0)));
  // Two rows between two observations: the later one wins, as one change.
  RatePolicy skipping(RateTable{.rows = rows});
  EXPECT_TRUE(skipping.observe(s.at(11.0)));
  EXPECT_DOUBLE_EQ(skipping.lambda(), 0.05);
  EXPECT_EQ(skipping.updates().size(), 2u);
}

TEST(MeasuredAlgorithm1, MeasuresMThenAppliesThePaperRule) {
  RatePolicy policy(MeasuredAlgorithm1{.lambda0 = 1.0,
                                       .delta = 0.25,
                                       .B = 1.0,
                                       .rho = 1.0,
                                       .d_max = 1.0,
                                       .safety = 2.0,
                                       .window = 1.0});
  const State s(1.0, 0.0, 0.0, 1.0);
  EXPECT_FALSE(policy.observe(s.at(0.0, 0.0)));  // before d_max: no measurement
  EXPECT_FALSE(policy.observe(s.at(1.0, 0.1)));  // the window opens at t = 1, Y = 0.1
  EXPECT_FALSE(policy.observe(s.at(1.5, 0.2)));  // not complete, and not due (t < 2 d_max)
  // t = 2: |0.3 - 0.1| / 1 = 0.2, M_hat = 2 * 0.2 / 1^2 = 0.4. f = 0.4 (1 * sqrt 2 + 0.5);
  // condition 2: -0.5 + 1 * f / 0.75 = 0.52 >= 0; lambda = 0.5 / (2 f) = 0.3265.
  EXPECT_TRUE(policy.observe(s.at(2.0, 0.3)));
  const double f = 0.4 * (std::sqrt(2.0) + 0.5);
  EXPECT_NEAR(policy.lambda(), 0.25 / f, 1e-12);
  EXPECT_NEAR(std::get<MeasuredAlgorithm1>(policy.model()).M_hat, 0.4, 1e-12);
  // The paper's policy with M = 0.4 takes the same step: the same rule.
  RatePolicy paper(
      Algorithm1{.lambda0 = 1.0, .delta = 0.25, .M = 0.4, .B = 1.0, .rho = 1.0, .d_max = 1.0});
  EXPECT_TRUE(paper.observe(s.at(2.0)));
  EXPECT_NEAR(paper.lambda(), policy.lambda(), 1e-15);
}

TEST(MeasuredAlgorithm1, NoUpdateWithoutMeasurement) {
  RatePolicy policy(MeasuredAlgorithm1{.B = 1.0, .rho = 1.0, .d_max = 1.0, .window = 1.0});
  const State s(1.0, 0.0, 0.0, 1.0);
  for (double t : {0.0, 1.0, 2.0, 3.0}) EXPECT_FALSE(policy.observe(s.at(t, 0.0)));  // M_hat = 0
  EXPECT_EQ(policy.kind(), "algorithm1-measured");
}

}  // namespace
}  // namespace popsim
