// Switch probabilities of every protocol against hand-computed values (protocol.hpp has the
// definitions). Payoffs p = (1, 3, 2) throughout unless said otherwise.
#include "popsim/model/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace popsim {
namespace {

// Compares all n^2 entries; `expected` is row-major.
void expect_matrix_near(const Matrix& actual, std::initializer_list<double> expected,
                        double tolerance) {
  const Index n = actual.rows();
  ASSERT_EQ(static_cast<Index>(expected.size()), n * n);
  Index k = 0;
  for (double value : expected) {
    EXPECT_NEAR(actual(k / n, k % n), value, tolerance)
        << "entry (" << k / n << ", " << k % n << ")";
    ++k;
  }
}

// The shares among the agents in the game are what matters: with half the population in
// transit (x halved) the probabilities are the same.
void expect_probabilities_for_shares(const Protocol& protocol, const Vector& x, const Vector& p,
                                     std::initializer_list<double> expected) {
  expect_matrix_near(protocol.switch_probabilities(x, p), expected, 1e-15);
  expect_matrix_near(protocol.switch_probabilities(0.5 * x, p), expected, 1e-15);
}

TEST(Smith, SwitchesTowardBetterStrategiesInProportionToTheGain) {
  // rho [p_j - p_i]_+ with rho = 1/4: from 1 (payoff 1) to 2 gains 2 -> 1/2, to 3 gains 1 ->
  // 1/4; from 3 to 2 gains 1 -> 1/4; nobody leaves 2, the best.
  const Matrix P =
      Protocol(Smith{0.25}).switch_probabilities(Vector{{0.5, 0.3, 0.2}}, Vector{{1, 3, 2}});
  expect_matrix_near(P, {0, 0.5, 0.25, 0, 0, 0, 0, 0.25, 0}, 0.0);
}

TEST(Smith, IgnoresTheState) {
  const Protocol smith(Smith{0.25});
  const Vector p = Vector{{1, 3, 2}};
  EXPECT_EQ(smith.switch_probabilities(Vector{{0.1, 0.1, 0.1}}, p),
            smith.switch_probabilities(Vector{{1, 0, 0}}, p));
}

TEST(Bnn, ComparesWithTheInGameAveragePayoff) {
  // x = (1/2, 1/4, 1/4): pbar = 1/2 + 3/4 + 2/4 = 7/4, excess payoffs [p - pbar]_+ =
  // (0, 5/4, 1/4). With rho = 1/5 every row is (0, 1/4, 1/20) except its own entry.
  expect_probabilities_for_shares(Protocol(Bnn{0.2}), Vector{{0.5, 0.25, 0.25}}, Vector{{1, 3, 2}},
                                  {0, 0.25, 0.05, 0, 0, 0.05, 0, 0.25, 0});
}

TEST(Pairwise, ImitatesInProportionToTheShareOfTheBetterStrategy) {
  // rho (x_j / s) [p_j - p_i]_+ with rho = 1/2, x = (1/2, 1/4, 1/4): 1 -> 2: 1/2 * 1/4 * 2 = 1/4,
  // 1 -> 3: 1/2 * 1/4 * 1 = 1/8, 3 -> 2: 1/2 * 1/4 * 1 = 1/8.
  expect_probabilities_for_shares(Protocol(Pairwise{0.5}), Vector{{0.5, 0.25, 0.25}},
                                  Vector{{1, 3, 2}}, {0, 0.25, 0.125, 0, 0, 0, 0, 0.125, 0});
}

TEST(Pairwise, NobodyToImitateWhenTheGameIsEmpty) {
  const Matrix P = Protocol(Pairwise{0.5}).switch_probabilities(Vector::Zero(3), Vector{{1, 3, 2}});
  EXPECT_EQ(P, Matrix::Zero(3, 3));
}

TEST(Pairwise, AnExtinctStrategyIsNeverImitated) {
  // x_2 = 0: nobody can be imitated into 2 although it pays best.
  const Matrix P =
      Protocol(Pairwise{0.5}).switch_probabilities(Vector{{0.5, 0.0, 0.5}}, Vector{{1, 3, 2}});
  EXPECT_EQ(P(0, 1), 0.0);
  EXPECT_EQ(P(2, 1), 0.0);
  EXPECT_DOUBLE_EQ(P(0, 2), 0.5 * 0.5 * 1.0);
}

TEST(Logit, ChoosesInProportionToExpOfPayoffOverEta) {
  // eta = 1, p = (0, ln 2, ln 3): weights (1, 2, 3)/6; choosing i again means staying.
  const Matrix P = Protocol(Logit{1.0})
                       .switch_probabilities(Vector{{0.2, 0.3, 0.5}},
                                             Vector{{0.0, std::log(2.0), std::log(3.0)}});
  expect_matrix_near(P, {0, 1.0 / 3, 0.5, 1.0 / 6, 0, 0.5, 1.0 / 6, 1.0 / 3, 0}, 1e-15);
}

TEST(Logit, LargePayoffsDoNotOverflow) {
  // p / eta = 10^5: exp would overflow to inf (inf / inf = NaN) without subtracting the
  // maximum. The differences are eta ln 2 and eta ln 3, so the weights are again (1, 2, 3)/6;
  // the tolerance covers the rounding of 1000 + 0.01 ln 2 (about 1e-13 / 0.01 in the exponent).
  const double eta = 0.01;
  const Vector p = Vector{{1000.0, 1000.0 + eta * std::log(2.0), 1000.0 + eta * std::log(3.0)}};
  const Matrix P = Protocol(Logit{eta}).switch_probabilities(Vector{{0.2, 0.3, 0.5}}, p);
  ASSERT_TRUE(P.allFinite());
  expect_matrix_near(P, {0, 1.0 / 3, 0.5, 1.0 / 6, 0, 0.5, 1.0 / 6, 1.0 / 3, 0}, 1e-9);
  // A payoff gap of 10^6 / eta: the worse strategy's weight underflows to exactly 0.
  const Matrix Q =
      Protocol(Logit{1.0}).switch_probabilities(Vector{{0.5, 0.5}}, Vector{{0.0, 1e6}});
  EXPECT_EQ(Q(0, 1), 1.0);
  EXPECT_EQ(Q(1, 0), 0.0);
}

TEST(Protocol, KindAndScale) {
  EXPECT_EQ(Protocol(Smith{0.25}).kind(), "smith");
  EXPECT_EQ(Protocol(Bnn{0.5}).kind(), "bnn");
  EXPECT_EQ(Protocol(Pairwise{0.5}).kind(), "pairwise");
  EXPECT_EQ(Protocol(Logit{0.1}).kind(), "logit");
  EXPECT_EQ(Protocol(Smith{0.25}).scale(), 0.25);
  EXPECT_EQ(Protocol(Logit{0.1}).scale(), 0.1);
  EXPECT_TRUE(Protocol(Smith{}).is_smith());
  EXPECT_FALSE(Protocol(Bnn{}).is_smith());
}

TEST(Protocol, OneStrategyNeverSwitches) {
  for (const Protocol& protocol :
       {Protocol(Smith{}), Protocol(Bnn{}), Protocol(Pairwise{}), Protocol(Logit{})}) {
    const Matrix P = protocol.switch_probabilities(Vector{{1.0}}, Vector{{5.0}});
    ASSERT_EQ(P.rows(), 1);
    EXPECT_EQ(P(0, 0), 0.0) << protocol.kind();
  }
}

}  // namespace
}  // namespace popsim
