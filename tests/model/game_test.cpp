#include "popsim/model/game.hpp"

#include <gtest/gtest.h>

namespace popsim {
namespace {

TEST(Game, RpsPayoffMatchesThePaper) {
  const Game game = Game::rps(1.0, 2.0);
  Vector x(3);
  x << 0.6, 0.3, 0.1;
  const Vector p = game.payoff(x);
  // F(x) = (-a x2 + b x3, b x1 - a x3, -a x1 + b x2) with a = 1, b = 2.
  EXPECT_DOUBLE_EQ(p[0], -0.3 + 0.2);
  EXPECT_DOUBLE_EQ(p[1], 1.2 - 0.1);
  EXPECT_DOUBLE_EQ(p[2], -0.6 + 0.6);
  EXPECT_TRUE(game.is_linear());
  EXPECT_EQ(game.kind(), "rps");
}

TEST(Game, CongestionPayoffAndJacobian) {
  Vector alpha(2), beta(2), x(2);
  alpha << 1.0, 0.5;
  beta << 2.0, 3.0;
  x << 0.25, 0.5;
  const Game game = Game::congestion(alpha, beta, 2.0);
  const Vector p = game.payoff(x);
  EXPECT_DOUBLE_EQ(p[0], -(1.0 + 2.0 * 0.0625));
  EXPECT_DOUBLE_EQ(p[1], -(0.5 + 3.0 * 0.25));
  const Matrix J = game.jacobian(x);
  EXPECT_DOUBLE_EQ(J(0, 0), -2.0 * 2.0 * 0.25);
  EXPECT_DOUBLE_EQ(J(1, 1), -3.0 * 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(J(0, 1), 0.0);
}

}  // namespace
}  // namespace popsim
