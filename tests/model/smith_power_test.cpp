// The protocol added through the registry alone (model/protocols/smith_power.hpp): rho_ij =
// rho [p_j - p_i]_+^k, against hand-written values, Smith's protocol at k = 1, its admissible
// bound worked out by hand, its kinks, its reading from a scenario file and the check of k, and
// its mean field against a hand-written Runge-Kutta solver of the delay-free ODE.
#include "popsim/model/protocols/smith_power.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "popsim/analysis/admissible.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/scenario/check.hpp"
#include "popsim/scenario/load.hpp"

namespace popsim {
namespace {

TEST(SmithPower, ProbabilitiesArePowersOfTheGains) {
  // p = (1, 3, 2), rho = 0.1, k = 2: from 1, gains 2 and 1 -> 0.4 and 0.1; from 3, gain 1 -> 0.1.
  const Matrix P = Protocol(SmithPower{0.1, 2.0})
                       .switch_probabilities(Vector{{0.5, 0.3, 0.2}}, Vector{{1, 3, 2}});
  const Matrix expected = (Matrix(3, 3) << 0, 0.4, 0.1, 0, 0, 0, 0, 0.1, 0).finished();
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-15);
  // k = 1.5: 0.1 * 2^1.5 = 0.2828...
  const Matrix Q = Protocol(SmithPower{0.1, 1.5})
                       .switch_probabilities(Vector{{0.5, 0.3, 0.2}}, Vector{{1, 3, 2}});
  EXPECT_NEAR(Q(0, 1), 0.1 * std::pow(2.0, 1.5), 1e-15);
  EXPECT_NEAR(Q(0, 2), 0.1, 1e-15);
}

TEST(SmithPower, KOneIsSmith) {
  const Vector x{{0.2, 0.3, 0.1, 0.4}};
  const Vector p{{0.3, -1.2, 2.5, 0.7}};
  EXPECT_EQ(Protocol(SmithPower{0.07, 1.0}).switch_probabilities(x, p),
            Protocol(Smith{0.07}).switch_probabilities(x, p));
}

TEST(SmithPower, AdmissibleBoundIsExactAtTheVertices) {
  // The paper's RPS (a = 1, b = 2): at x = e_1, p = (0, 2, -1); strategy 3 earns the least and
  // its row sums (0 + 1)^2 + (2 + 1)^2 = 10; the other vertices by symmetry, p = 0 at x = 0.
  const AdmissibleScale bound = admissible_scale(Game::rps(1.0, 2.0), Protocol(SmithPower{}));
  EXPECT_TRUE(bound.exact);
  EXPECT_DOUBLE_EQ(bound.value, 0.1);
}

TEST(SmithPower, KinksAreThoseOfSmith) {
  const auto kinks = SmithPower::switching_functions(3);
  ASSERT_EQ(kinks.size(), 3u);
  EXPECT_EQ(kinks[0].up, 1);
  EXPECT_EQ(kinks[0].down, 0);
}

TEST(SmithPower, ReadFromAScenarioAndChecked) {
  const std::string game = "[game]\nkind = \"rps\"\n[protocol]\nkind = \"smith-power\"\n";
  // k = 3: the vertex row sum is 1^3 + 3^3 = 28, so rho up to 1/28 is admissible.
  const Scenario s = parse_scenario(game + "rho = 0.03\nk = 3\n", "power.toml");
  const auto& protocol = std::get<SmithPower>(s.populations[0].protocol.model());
  EXPECT_EQ(protocol.rho, 0.03);
  EXPECT_EQ(protocol.k, 3.0);
  EXPECT_EQ(s.populations[0].protocol.kind(), "smith-power");
  try {
    parse_scenario(game + "k = 0.5\n", "power.toml");
    FAIL() << "k = 0.5 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "protocol.k");
    EXPECT_EQ(e.where().line, 5);
    EXPECT_EQ(e.reason(), "must be >= 1, got 0.5");
  }
  EXPECT_THROW(parse_scenario(game + "rho = 0.2\n", "power.toml"), InputError);  // rho_max 0.1
  EXPECT_THROW(parse_scenario(game + "eta = 1\n", "power.toml"), InputError);    // logit's key
}

// x' = lambda (sum_j x_j rho_ji - x_i sum_j rho_ij) written out for this protocol, by classical
// RK4 with a fixed step: the hand-written reference of the mean field without delays.
Vector reference_solution(const Matrix& A, double rho, double k, Vector x, double horizon,
                          int steps) {
  const auto field = [&](const Vector& state) {
    const Vector p = A * state;
    Vector dx = Vector::Zero(state.size());
    for (Index i = 0; i < state.size(); ++i)
      for (Index j = 0; j < state.size(); ++j) {
        const double gain = p[j] - p[i];
        const double flow = gain > 0.0 ? state[i] * rho * std::pow(gain, k) : 0.0;
        dx[i] -= flow;
        dx[j] += flow;
      }
    return dx;
  };
  const double h = horizon / steps;
  for (int s = 0; s < steps; ++s) {
    const Vector k1 = field(x), k2 = field(x + 0.5 * h * k1), k3 = field(x + 0.5 * h * k2),
                 k4 = field(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

TEST(SmithPower, MeanFieldMatchesAHandWrittenSolver) {
  Problem problem;
  problem.game = Game::rps(1.0, 2.0);
  problem.populations[0].protocol = Protocol(SmithPower{0.08, 2.0});
  problem.populations[0].delays = Delays::none(3);
  problem.populations[0].x0 = Vector{{0.6, 0.3, 0.1}};
  problem.time = {.horizon = 10.0, .output_step = 1.0};
  const MeanfieldResult solved = solve_meanfield(problem, MeanfieldSpec{0.01});
  const Vector reference = reference_solution(std::get<LinearGame>(problem.game.model()).A, 0.08,
                                              2.0, problem.populations[0].x0, 10.0, 200000);
  // The reference's fixed steps cross the kinks (where [gap]_+^2 loses its second derivative)
  // with a local error of order h^3 = 1.25e-16, far below this tolerance.
  EXPECT_LT((solved.path.x(solved.path.rows() - 1) - reference).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace popsim
