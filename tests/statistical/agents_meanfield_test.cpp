// Large N follows the mean field: for the paper's fig1 with N = 10^5 the exact simulator's
// in-game shares stay within 0.02 of the mean-field solution over t <= 30 (sup over the rows and
// the strategies). The fluctuations are of order N^(-1/2) = 0.003 times a growth factor along
// the oscillation; 0.02 leaves room for that but not for a wrong rate, delay or protocol (those
// move the path by O(1) within a few periods).
//
// The mean field is integrated here, independently of the project's solver: classical RK4 on
// x_i' = sum_j phi_ji(t - d_ji) - sum_j phi_ij(t), phi_ij = lambda x_i rho_ij(F(x)), with the
// delays on the grid, so that the arrival term of stage k reuses the departure flux of stage k
// of the step d_ji / h earlier (zero before t = 0). The step is checked by halving it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../agents/test_scenarios.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {
namespace {

class DelayedMeanField {
 public:
  DelayedMeanField(const Scenario& s, double lambda, double step)
      : s_(s), n_(s.strategies()), lambda_(lambda), h_(step), lag_(n_ * n_) {
    for (Index j = 0; j < n_; ++j)
      for (Index i = 0; i < n_; ++i)
        lag_[j * n_ + i] = static_cast<long>(std::lround(s.delays.d(j, i) / h_));
  }

  // x at t = k * every * h for k = 0 .. rows - 1.
  std::vector<Vector> solve(long rows, long every) {
    std::vector<Vector> out;
    Vector x = s_.x0;
    out.push_back(x);
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    for (long m = 0; out.size() < static_cast<std::size_t>(rows); ++m) {
      Vector k[4];
      for (int stage = 0; stage < 4; ++stage) {
        const Vector xs = stage == 0 ? x : Vector(x + c[stage] * h_ * k[stage - 1]);
        flux_.push_back(departures(xs));
        k[stage] = derivative(m, stage);
      }
      x += h_ / 6.0 * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3]);
      if ((m + 1) % every == 0) out.push_back(x);
    }
    return out;
  }

 private:
  Matrix departures(const Vector& x) const {
    const Vector p = s_.game.payoff(x);
    Matrix rho = s_.protocol.switch_probabilities(x, p);
    for (Index i = 0; i < n_; ++i) rho.row(i) *= lambda_ * x[i];
    return rho;  // phi(i, j)
  }
  // Arrivals from the stored fluxes minus the current departures.
  Vector derivative(long m, int stage) const {
    const Matrix& now = flux_.back();
    Vector dx = -now.rowwise().sum();
    for (Index j = 0; j < n_; ++j) {
      for (Index i = 0; i < n_; ++i) {
        if (i == j) continue;
        const long then = m - lag_[j * n_ + i];
        if (then >= 0) dx[i] += flux_[static_cast<std::size_t>(4 * then + stage)](j, i);
      }
    }
    return dx;
  }

  const Scenario& s_;
  Index n_;
  double lambda_, h_;
  std::vector<long> lag_;
  std::vector<Matrix> flux_;  // 4 per step: the stage departures
};

double sup_distance(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  double sup = 0.0;
  for (std::size_t r = 0; r < a.size(); ++r)
    sup = std::max(sup, (a[r] - b[r]).cwiseAbs().maxCoeff());
  return sup;
}

TEST(AgentsMeanField, Fig1WithTenToTheFiveAgentsFollowsTheMeanField) {
  const Scenario s = testing::paper_fig1(100000, 30.0);
  // Rows every 0.1: h = 0.01 and 0.005 give 10 and 20 steps per row.
  const std::vector<Vector> coarse = DelayedMeanField(s, 1.0, 0.01).solve(301, 10);
  const std::vector<Vector> fine = DelayedMeanField(s, 1.0, 0.005).solve(301, 20);
  EXPECT_LT(sup_distance(coarse, fine), 1e-6);  // the reference solution is converged

  Engine rng = stream(1, 0);
  const SimulationResult result = simulate_exact(s, rng);
  ASSERT_EQ(result.path.rows(), 301);
  std::vector<Vector> agents;
  for (Index r = 0; r < result.path.rows(); ++r) agents.push_back(result.path.x(r));
  const double sup = sup_distance(agents, fine);
  ::testing::Test::RecordProperty("sup_error", std::to_string(sup));
  EXPECT_LT(sup, 0.02);
}

}  // namespace
}  // namespace popsim
