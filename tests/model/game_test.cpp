#include "popsim/model/game.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// The paper's rps as a function: what the Python module's Game.from_callable builds.
Game callable_rps(bool with_jacobian) {
  const Matrix A = std::get<LinearGame>(Game::rps(1.0, 2.0).model()).A;
  CallableGame::Jacobian jacobian;
  if (with_jacobian) jacobian = [A](const Vector&) { return A; };
  return Game::callable(
      3, [A](const Vector& x, Vector& p) { p = A * x; }, jacobian);
}

TEST(Game, CallablePayoffsAreTheFunctions) {
  const Game game = callable_rps(true);
  const Vector x = (Vector(3) << 0.6, 0.3, 0.1).finished();
  EXPECT_EQ(game.kind(), "callable");
  EXPECT_FALSE(game.is_linear());
  EXPECT_EQ(game.size(), 3);
  EXPECT_EQ(game.payoff(x), Game::rps(1.0, 2.0).payoff(x));
  EXPECT_EQ(game.jacobian(x), Game::rps(1.0, 2.0).jacobian(x));
}

TEST(Game, CallableJacobianByDifferencesStaysInTheStateSpace) {
  // sqrt(x) is not defined below 0: at x_1 = 0 the difference must be one-sided.
  const Game game = Game::callable(2, [](const Vector& x, Vector& p) {
    p[0] = std::sqrt(x[0]) + x[1] * x[1];
    p[1] = x[0] * x[1];
  });
  const Matrix J = game.jacobian((Vector(2) << 0.0, 0.5).finished());
  EXPECT_TRUE(J.allFinite());
  EXPECT_NEAR(J(0, 1), 1.0, 1e-8);  // d/dx2 of x2^2 at 0.5, central
  EXPECT_NEAR(J(1, 0), 0.5, 1e-8);  // d/dx1 of x1 x2, one-sided at x1 = 0
  const Matrix central = callable_rps(false).jacobian((Vector(3) << 0.2, 0.3, 0.5).finished());
  EXPECT_LT((central - callable_rps(true).jacobian(Vector::Zero(3))).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace popsim
