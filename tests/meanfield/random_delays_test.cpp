// The mean field with random transit times: Erlang delays by the linear chain trick against the
// quadrature path and against an independent solver written here; exponential delays against
// the closed form of a 2-strategy case; the observed convergence order; mass conservation for
// the laws the quadrature handles.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

// The paper's RPS (a = 1, b = 2), Smith at rho = 0.25, abs_diff delays of scale 1 with the
// given law, started away from the equilibrium, at lambda = 1.
Problem rps_with(const TransitLaw& law, double horizon = 20.0) {
  Problem problem;
  problem.time.horizon = horizon;
  problem.time.output_step = 0.1;
  Population& p = problem.populations.front();
  p.protocol = Protocol{Smith{0.25}};
  p.delays.law = law;
  p.x0 = Eigen::Vector3d(0.6, 0.3, 0.1);
  return problem;
}

MeanfieldResult solve(const Problem& problem, double step, bool chain_trick = true) {
  MeanfieldOptions options = meanfield_options(problem, MeanfieldSpec{step});
  options.chain_trick = chain_trick;
  return solve_meanfield(problem, options);
}

// sup over the common output rows of |x_a - x_b| and |y_a - y_b|.
double sup_difference(const Trajectory& a, const Trajectory& b) {
  double sup = 0.0;
  for (Index r = 0; r < std::min(a.rows(), b.rows()); ++r)
    sup = std::max(
        {sup, (a.x(r) - b.x(r)).cwiseAbs().maxCoeff(), (a.y(r) - b.y(r)).cwiseAbs().maxCoeff()});
  return sup;
}

double worst_mass_error(const Trajectory& path) {
  double worst = 0.0;
  for (Index r = 0; r < path.rows(); ++r)
    worst = std::max(worst, std::abs(path.x(r).sum() + path.y(r).sum() - 1.0));
  return worst;
}

TEST(RandomDelays, ErlangChainAgreesWithQuadrature) {
  const Problem problem = rps_with(TransitLaw::erlang(4));
  const MeanfieldResult chain = solve(problem, 0.01, true);
  const MeanfieldResult quadrature = solve(problem, 0.01, false);
  ASSERT_EQ(chain.path.rows(), quadrature.path.rows());
  // The issue asks agreement to 1e-6 (measured 2.6e-7 when written: the quadrature's error; the
  // chain's own is ~3e-10 at this step).
  EXPECT_LT(sup_difference(chain.path, quadrature.path), 1e-6);
  EXPECT_LT(worst_mass_error(chain.path), 1e-12);
  EXPECT_LT(worst_mass_error(quadrature.path), 1e-12);
  // The law matters: the fixed delays of the same means give another path.
  EXPECT_GT(sup_difference(chain.path, solve(rps_with(TransitLaw::fixed()), 0.01).path), 1e-3);
}

// An independent solver for the Erlang case: the augmented ODE (x and every pair's k stages),
// classical RK4 on a uniform fine grid, written from the model's definition alone.
std::vector<Eigen::Vector3d> hand_written_erlang(int k, double horizon, double h,
                                                 double output_step) {
  const Eigen::Matrix3d A = Game::rps(1.0, 2.0).jacobian(Eigen::Vector3d::Zero());
  constexpr int n = 3;
  const int pairs = n * (n - 1);
  const int size = n + pairs * k;
  const auto slope = [&](const Vector& s) {
    Vector ds = Vector::Zero(size);
    const Eigen::Vector3d x = s.head<3>();
    const Eigen::Vector3d p = A * x;
    int pair = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        if (i == j) continue;
        const double rate = k / static_cast<double>(std::abs(i - j));  // d_ji = |i - j|
        const double flux = x[j] * 0.25 * std::max(p[i] - p[j], 0.0);
        const int z = n + pair * k;
        ds[j] -= flux;
        ds[z] += flux - rate * s[z];
        for (int m = 1; m < k; ++m) ds[z + m] = rate * (s[z + m - 1] - s[z + m]);
        ds[i] += rate * s[z + k - 1];
        ++pair;
      }
    return ds;
  };
  Vector s = Vector::Zero(size);
  s.head<3>() = Eigen::Vector3d(0.6, 0.3, 0.1);
  std::vector<Eigen::Vector3d> out{s.head<3>()};
  const int steps = static_cast<int>(std::lround(horizon / h));
  const int every = static_cast<int>(std::lround(output_step / h));
  for (int m = 1; m <= steps; ++m) {
    const Vector k1 = slope(s), k2 = slope(s + 0.5 * h * k1), k3 = slope(s + 0.5 * h * k2);
    const Vector k4 = slope(s + h * k3);
    s += (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
    if (m % every == 0) out.push_back(s.head<3>());
  }
  return out;
}

TEST(RandomDelays, ErlangChainAgreesWithAnIndependentSolver) {
  const Problem problem = rps_with(TransitLaw::erlang(3), 10.0);
  const Trajectory path = solve(problem, 0.01).path;
  // The hand-written solver does not land on the protocol's kinks: first order there, so it
  // takes steps of 2.5e-4 to be well within the tolerance (measured 1.7e-10 with the chains'
  // exact propagator; the issue asks 1e-6, 1e-8 leaves a factor 60).
  const auto reference = hand_written_erlang(3, 10.0, 2.5e-4, 0.1);
  ASSERT_EQ(static_cast<Index>(reference.size()), path.rows());
  double sup = 0.0;
  for (Index r = 0; r < path.rows(); ++r)
    sup = std::max(sup, (path.x(r) - reference[static_cast<std::size_t>(r)]).cwiseAbs().maxCoeff());
  EXPECT_LT(sup, 1e-8);
}

// Two strategies of constant payoffs 0 and 1 under Smith at rho: only 0 -> 1 moves, at rate
// lambda rho x_0, so x_0 = exp(-a t) (a = lambda rho) and, with exponential transit of mean d,
// y' = a x_0 - y / d: y(t) = a (exp(-a t) - exp(-t / d)) / (1 / d - a) (a = 0.5, d = 4).
TEST(RandomDelays, ExponentialMatchesTheClosedForm) {
  Problem problem;
  problem.game = Game::matrix(Matrix::Zero(2, 2), Eigen::Vector2d(0.0, 1.0));
  problem.time.horizon = 10.0;
  problem.time.output_step = 0.5;
  Population& p = problem.populations.front();
  p.protocol = Protocol{Smith{0.5}};
  p.delays = Delays::uniform(2, 4.0);
  p.delays.law = TransitLaw::exponential();
  p.x0 = Eigen::Vector2d(1.0, 0.0);
  const double a = 0.5, d = 4.0;
  for (const bool chain : {true, false}) {
    const Trajectory path = solve(problem, 0.01, chain).path;
    double sup = 0.0;
    for (Index r = 0; r < path.rows(); ++r) {
      const double t = path.time(r);
      const double x0 = std::exp(-a * t);
      const double y = a * (std::exp(-a * t) - std::exp(-t / d)) / (1.0 / d - a);
      sup = std::max({sup, std::abs(path.x(r)[0] - x0), std::abs(path.y(r)[1] - y),
                      std::abs(path.x(r)[1] - (1.0 - x0 - y))});
    }
    // The chain is the exact ODE: the error is x's own Runge-Kutta error at h = 0.01 (measured
    // 3.7e-12 with Runge-Kutta stages, 2.6e-12 with the exact propagator). The quadrature is
    // second order (measured 5.6e-6 at h = 0.01, 1.4e-6 at 0.005): the density's largest at 0,
    // and every node's arrivals switch on with a small jump as the first departures reach it.
    EXPECT_LT(sup, chain ? 1e-10 : 2e-5) << (chain ? "chain" : "quadrature");
  }
}

// The observed order of the solver against step refinement: errors against a run at h / 2 of
// the finest, at h = 0.04, 0.02, 0.01.
std::vector<double> observed_orders(const Problem& problem, bool chain_trick) {
  const Trajectory reference = solve(problem, 0.0025, chain_trick).path;
  std::vector<double> errors;
  for (double h : {0.04, 0.02, 0.01})
    errors.push_back(sup_difference(solve(problem, h, chain_trick).path, reference));
  return {std::log2(errors[0] / errors[1]), std::log2(errors[1] / errors[2])};
}

TEST(RandomDelays, ConvergenceOrder) {
  for (const auto& [law, chain] :
       std::vector<std::pair<TransitLaw, bool>>{{TransitLaw::erlang(4), true},
                                                {TransitLaw::erlang(4), false},
                                                {TransitLaw::lognormal(0.5), false}}) {
    const std::vector<double> orders = observed_orders(rps_with(law, 10.0), chain);
    std::printf("%s (%s): observed orders %.2f, %.2f\n", law.describe().c_str(),
                chain ? "chain" : "quadrature", orders[0], orders[1]);
    // The chain: the fourth-order steps on an ODE, kinks landed on (3 leaves room for the
    // pre-asymptotic range). The quadrature: second order (each node's arrivals start with a
    // jump that no step lands on); 1.7 leaves the same room.
    for (double order : orders) EXPECT_GT(order, chain ? 3.0 : 1.7) << law.describe();
  }
}

TEST(RandomDelays, QuadratureKeepsMassForEveryLaw) {
  auto shape = std::make_shared<EmpiricalShape>(
      EmpiricalShape::from_samples({0.5, 0.7, 1.0, 1.0, 1.6, 2.2}, "test"));
  for (const TransitLaw& law :
       {TransitLaw::gamma(0.5), TransitLaw::uniform(0.5), TransitLaw::lognormal(1.0),
        TransitLaw::of_shape(shape),
        TransitLaw::of_shape(std::make_shared<EmpiricalShape>(
            EmpiricalShape::from_histogram({0.0, 1.0, 3.0}, {1.0, 3.0}, "test")))}) {
    const Trajectory path = solve(rps_with(law), 0.01).path;
    EXPECT_LT(worst_mass_error(path), 1e-12) << law.describe();
    EXPECT_GE(path.y(path.rows() - 1).minCoeff(), 0.0) << law.describe();
  }
}

}  // namespace
}  // namespace popsim
