// Delay factories: d(j, i) is the transit time of a switch j -> i.
#include "popsim/model/delays.hpp"

#include <gtest/gtest.h>

namespace popsim {
namespace {

TEST(Delays, AbsDiffIsThePapersChoice) {
  // d_ji = |i - j|: [[0, 1, 2], [1, 0, 1], [2, 1, 0]]; d_i = column sums (3, 2, 3).
  const Delays delays = Delays::abs_diff(3, 1.0);
  Matrix expected(3, 3);
  expected << 0, 1, 2, 1, 0, 1, 2, 1, 0;
  EXPECT_EQ(delays.d, expected);
  EXPECT_EQ(delays.size(), 3);
  EXPECT_EQ(delays.max(), 2.0);
  EXPECT_EQ(delays.into_totals(), Eigen::Vector3d(3, 2, 3));
}

TEST(Delays, AbsDiffScales) {
  const Delays delays = Delays::abs_diff(3, 0.5);
  EXPECT_EQ(delays.d(0, 2), 1.0);
  EXPECT_EQ(delays.d(2, 1), 0.5);
  EXPECT_EQ(delays.max(), 1.0);
}

TEST(Delays, Uniform) {
  // Every switch takes 1.5, staying takes nothing; d_i = 2 * 1.5.
  const Delays delays = Delays::uniform(3, 1.5);
  Matrix expected = Matrix::Constant(3, 3, 1.5);
  expected.diagonal().setZero();
  EXPECT_EQ(delays.d, expected);
  EXPECT_EQ(delays.into_totals(), Eigen::Vector3d(3, 3, 3));
}

TEST(Delays, None) {
  const Delays delays = Delays::none(4);
  EXPECT_EQ(delays.d, Matrix::Zero(4, 4));
  EXPECT_EQ(delays.max(), 0.0);
}

TEST(Delays, IntoTotalsSumsOverOrigins) {
  // Asymmetric: 1 -> 2 takes 1, 2 -> 1 takes 3. d_1 = d(2, 1) = 3 (into 1), d_2 = d(1, 2) = 1.
  Matrix d(2, 2);
  d << 0, 1, 3, 0;
  EXPECT_EQ((Delays::matrix(d)).into_totals(), Eigen::Vector2d(3, 1));
}

TEST(Delays, OneStrategyAndEmpty) {
  EXPECT_EQ(Delays::abs_diff(1, 1.0).d, Matrix::Zero(1, 1));
  EXPECT_EQ(Delays::uniform(1, 2.0).max(), 0.0);
  EXPECT_EQ(Delays{}.max(), 0.0);
}

}  // namespace
}  // namespace popsim
