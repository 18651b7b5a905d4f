// The constants of the paper's Algorithm 1 and the policy factory, for the paper's game
// (RPS a = 1, b = 2, Smith rho = 1/4, d_ji = |i - j|).
#include "popsim/analysis/algorithm1_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "popsim/analysis/rate_policy.hpp"
#include "popsim/core/error.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

TEST(JacobianBound, PaperRpsIsSqrtSeven) {
  // A is circulant with first row (0, -1, 2), hence normal: its singular values are the moduli
  // of its eigenvalues 0 - w^k + 2 w^(2k) (w = e^(2 pi i / 3)): 1 for k = 0 and
  // |-1 + 2 w|^2 = 1 + 4 - 4 Re w = 7 for k = 1, 2. B = sqrt 7 (the paper's 2.65).
  EXPECT_NEAR(jacobian_bound(Game::rps(1.0, 2.0)), std::sqrt(7.0), 1e-12);
}

TEST(JacobianBound, CongestionIsLargestSlopeAtFullLoad) {
  // DF = -diag(beta_i e x_i^(e - 1)), largest at x_i = 1: max(1 * 2, 3 * 2) = 6.
  Vector alpha(2), beta(2);
  alpha << 0.0, 1.0;
  beta << 1.0, 3.0;
  EXPECT_DOUBLE_EQ(jacobian_bound(Game::congestion(alpha, beta, 2.0)), 6.0);
}

TEST(Algorithm1M, PaperValue) {
  // d_i = (3, 2, 3), sqrt(sum d_i^2) = sqrt 22; M = (1 + 2 (1/4) sqrt 7 sqrt 3) 3 sqrt 22
  // = (1 + sqrt(21)/2) 3 sqrt 22 = 46.312...
  const double M = algorithm1_M(3, 0.25, std::sqrt(7.0), Delays::abs_diff(3, 1.0));
  EXPECT_NEAR(M, (1.0 + std::sqrt(21.0) / 2.0) * 3.0 * std::sqrt(22.0), 1e-12);
  EXPECT_NEAR(M, 46.31, 0.01);
}

TEST(Algorithm1M, NoDelaysNoConstant) {
  EXPECT_EQ(algorithm1_M(3, 0.25, std::sqrt(7.0), Delays::none(3)), 0.0);
}

Problem paper_problem() {
  Problem problem;
  problem.game = Game::rps(1.0, 2.0);
  problem.populations[0].protocol = Protocol(Smith{0.25});
  problem.populations[0].delays = Delays::abs_diff(3, 1.0);
  problem.populations[0].rate = Algorithm1Spec{.lambda = 1.0};
  return problem;
}

TEST(MakeRatePolicy, Algorithm1TakesThePapersConstants) {
  const RatePolicy policy = make_rate_policy(paper_problem());
  const auto& a = std::get<Algorithm1>(policy.model());
  EXPECT_NEAR(a.B, std::sqrt(7.0), 1e-12);
  EXPECT_NEAR(a.M, 46.31, 0.01);
  EXPECT_EQ(a.d_max, 2.0);
  EXPECT_EQ(a.rho, 0.25);
  EXPECT_EQ(a.lambda0, 1.0);
  EXPECT_EQ(policy.lambda(), 1.0);
}

TEST(MakeRatePolicy, OverridesWin) {
  Problem problem = paper_problem();
  problem.populations[0].rate = Algorithm1Spec{.lambda = 1.0, .M = 10.0, .B = 3.0};
  const RatePolicy policy = make_rate_policy(problem);  // a named policy: `a` refers into it
  const auto& a = std::get<Algorithm1>(policy.model());
  EXPECT_EQ(a.M, 10.0);
  EXPECT_EQ(a.B, 3.0);
}

TEST(MakeRatePolicy, FixedAndErrors) {
  Problem problem = paper_problem();
  problem.populations[0].rate = FixedRateSpec{0.5};
  EXPECT_EQ(make_rate_policy(problem).lambda(), 0.5);
  problem.populations[0].rate = Algorithm1Spec{};
  problem.populations[0].protocol = Protocol(Bnn{0.25});
  EXPECT_THROW(make_rate_policy(problem), InputError);
}

}  // namespace
}  // namespace popsim
