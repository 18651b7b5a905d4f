// The mean field of several populations.
// 1. Two identical classes of masses 0.3 and 0.7 sharing one game are one population: their
//    aggregate follows the one-population solution to 1e-12 (the solver takes the same steps;
//    only the rounding of the split masses differs). With pairwise imitation this also checks
//    that each class normalises its protocol by its own mass, and with Algorithm 1 per class that
//    each policy observes its own class's shares.
// 2. Against an independent solver written here: a bimatrix game of two populations with logit
//    protocols of different eta, delays 0.5 and 1.0 and rates 1 and 0.5. It is classical RK4 on
//    a grid h = 1/256 that divides both delays, the delayed fluxes read from the past steps'
//    cubic Hermite interpolant of x (one-sided within each step, so the jumps at t = d are
//    respected). Both are 4th order; the difference is measured, not assumed (see the test).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../paper_scenarios.hpp"
#include "../population_problems.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

const auto vec = testing::values;

double aggregate_distance(const Trajectory& one, const Trajectory& two) {
  EXPECT_EQ(one.rows(), two.rows());
  double sup = 0.0;
  // Element by element: g++ 12 at -O3 sees Eigen's two-double packets on these 3-vectors as
  // reads past their end (a false -Warray-bounds, fatal under CI's -Werror).
  for (Index r = 0; r < one.rows(); ++r) {
    const Vector x1 = one.x(r), y1 = one.y(r), x2 = two.x(r), y2 = two.y(r);
    for (Index i = 0; i < 3; ++i)
      sup =
          std::max({sup, std::abs(x2[i] + x2[i + 3] - x1[i]), std::abs(y2[i] + y2[i + 3] - y1[i])});
    sup = std::max({sup, std::abs(two.lambda(r, 0) - one.lambda(r)),
                    std::abs(two.lambda(r, 1) - one.lambda(r))});
  }
  return sup;
}

void expect_split_is_one(const Problem& one) {
  const MeanfieldOptions options = meanfield_options(one, MeanfieldSpec{});
  const MeanfieldResult a = solve_meanfield(one, options);
  const MeanfieldResult b = solve_meanfield(testing::split_in_two(one), options);
  EXPECT_LT(aggregate_distance(a.path, b.path), 1e-12);
  // Each class keeps its mass exactly (to rounding).
  const Trajectory& path = b.path;
  for (Index r = 0; r < path.rows(); ++r) {
    EXPECT_NEAR(path.x(r).head(3).sum() + path.y(r).head(3).sum(), 0.3, 1e-14);
    EXPECT_NEAR(path.x(r).tail(3).sum() + path.y(r).tail(3).sum(), 0.7, 1e-14);
  }
}

TEST(MeanfieldPopulations, IdenticalClassesAreOnePopulation) {
  expect_split_is_one(testing::paper_scenario(1.0));
}

TEST(MeanfieldPopulations, IdenticalImitatingClassesAreOnePopulation) {
  Problem one = testing::paper_scenario(0.5);
  one.populations[0].protocol = Protocol{Pairwise{0.5}};
  expect_split_is_one(one);
}

TEST(MeanfieldPopulations, IdenticalClassesTunedByAlgorithm1AreOnePopulation) {
  expect_split_is_one(testing::paper_fig3());
}

// ---- the independent solver -------------------------------------------------------------

struct Pair {
  Index from, to;
  int lag;  // delay in steps
};

class BimatrixLogitSolver {
 public:
  BimatrixLogitSolver(Matrix A, std::vector<double> eta, std::vector<double> lambda,
                      std::vector<double> delay, double h)
      : A_(std::move(A)), eta_(std::move(eta)), lambda_(std::move(lambda)), h_(h) {
    for (int p = 0; p < 2; ++p)
      for (Index j = 0; j < 2; ++j)
        for (Index i = 0; i < 2; ++i)
          if (i != j)
            pairs_.push_back(
                {2 * p + j, 2 * p + i,
                 static_cast<int>(std::lround(delay[static_cast<std::size_t>(p)] / h))});
  }

  // x(t) at t = k h for k = 0..steps.
  std::vector<Vector> solve(const Vector& x0, int steps) {
    xs_ = {x0};
    right_.clear();
    left_.clear();
    for (int k = 0; k < steps; ++k) {
      const Vector& x = xs_.back();
      const Vector k1 = derivative(x, k, 0);
      const Vector k2 = derivative(x + 0.5 * h_ * k1, k, 1);
      const Vector k3 = derivative(x + 0.5 * h_ * k2, k, 1);
      const Vector k4 = derivative(x + h_ * k3, k, 2);
      right_.push_back(k1);
      xs_.push_back(x + h_ / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
      left_.push_back(derivative(xs_.back(), k, 2));  // x' at the step's end, from inside it
    }
    return xs_;
  }

 private:
  // Flux j -> i at the state x: lambda_p x_j softmax(F_p(x) / eta_p)_i within population p.
  double flux(const Vector& x, const Pair& pair) const {
    const int p = static_cast<int>(pair.from / 2);
    const Vector payoff = A_ * x;
    const double e = eta_[static_cast<std::size_t>(p)];
    const double a = payoff[2 * p], b = payoff[2 * p + 1];
    const double top = std::max(a, b);
    const double wa = std::exp((a - top) / e), wb = std::exp((b - top) / e);
    const double share = (pair.to == 2 * p ? wa : wb) / (wa + wb);
    return lambda_[static_cast<std::size_t>(p)] * x[pair.from] * share;
  }

  // x within step q at its start (0), middle (1) or end (2), from inside the step.
  Vector past_state(int q, int where) const {
    const auto s = static_cast<std::size_t>(q);
    if (where == 0) return xs_[s];
    if (where == 2) return xs_[s + 1];
    return 0.5 * (xs_[s] + xs_[s + 1]) + h_ / 8.0 * (right_[s] - left_[s]);
  }

  // x' during step k at its start, middle or end, with the state x there; the arrivals come
  // from step k - lag >= 1 steps back at the same position (zero before t = 0).
  Vector derivative(const Vector& x, int k, int where) const {
    Vector dx = Vector::Zero(x.size());
    for (const Pair& pair : pairs_) {
      dx[pair.from] -= flux(x, pair);
      const int q = k - pair.lag;
      if (q >= 0) dx[pair.to] += flux(past_state(q, where), pair);
    }
    return dx;
  }

  Matrix A_;
  std::vector<double> eta_, lambda_;
  double h_;
  std::vector<Pair> pairs_;
  std::vector<Vector> xs_, right_, left_;
};

Problem two_population_logit() {
  Problem problem =
      testing::bimatrix(testing::block_population("drivers", 0.6, Protocol{Logit{0.5}}, 0.5,
                                                  vec({0.8, 0.2}), FixedRateSpec{1.0}),
                        testing::block_population("fleet", 0.4, Protocol{Logit{0.2}}, 1.0,
                                                  vec({0.3, 0.7}), FixedRateSpec{0.5}),
                        20.0);
  problem.time.output_step = 0.5;
  return problem;
}

TEST(MeanfieldPopulations, MatchesAnIndependentSolverWithDifferentDelaysAndRates) {
  const Problem problem = two_population_logit();
  const double h = 1.0 / 256.0;
  Matrix A = std::get<LinearGame>(problem.game.model()).A;
  BimatrixLogitSolver independent(A, {0.5, 0.2}, {1.0, 0.5}, {0.5, 1.0}, h);
  const std::vector<Vector> xs = independent.solve(flat_initial_state(problem), 20 * 256);

  MeanfieldOptions options = meanfield_options(problem, MeanfieldSpec{});
  options.step = 1.0 / 128.0;
  const MeanfieldResult result = solve_meanfield(problem, options);
  ASSERT_EQ(result.path.rows(), 41);
  double sup = 0.0, moved = 0.0;
  for (Index r = 0; r < result.path.rows(); ++r) {
    const Vector& reference = xs[static_cast<std::size_t>(r * 128)];
    sup = std::max(sup, (result.path.x(r) - reference).cwiseAbs().maxCoeff());
    moved = std::max(moved, (reference - xs.front()).cwiseAbs().maxCoeff());
    // Every population keeps its mass: in game plus in transit.
    EXPECT_NEAR(result.path.x(r).head(2).sum() + result.path.y(r).head(2).sum(), 0.6, 1e-14);
    EXPECT_NEAR(result.path.x(r).tail(2).sum() + result.path.y(r).tail(2).sum(), 0.4, 1e-14);
  }
  ::testing::Test::RecordProperty("sup_difference", fmt::format("{:.3e}", sup));
  // The path moves by O(0.1). Both solvers are 4th order; at h = 1/128 (popsim) and 1/256
  // (here) they differ by 3e-12 (measured when the test was written). 1e-9 leaves room for
  // rounding on other compilers but not for a lower-order mistake: mishandling the jump of the
  // arrivals at t = d costs O(h), a wrong rate or delay O(0.01) (next test).
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(sup, 1e-9);
}

// The comparison has power: a fleet revising at 0.55 instead of 0.5 is far off.
TEST(MeanfieldPopulations, TheIndependentSolverSeesAWrongRate) {
  Problem problem = two_population_logit();
  problem.populations[1].rate = FixedRateSpec{0.55};
  Matrix A = std::get<LinearGame>(problem.game.model()).A;
  BimatrixLogitSolver independent(A, {0.5, 0.2}, {1.0, 0.5}, {0.5, 1.0}, 1.0 / 64.0);
  const std::vector<Vector> xs = independent.solve(flat_initial_state(problem), 20 * 64);
  const MeanfieldResult result = solve_meanfield(problem, MeanfieldSpec{});
  double sup = 0.0;
  for (Index r = 0; r < result.path.rows(); ++r)
    sup = std::max(sup,
                   (result.path.x(r) - xs[static_cast<std::size_t>(r * 32)]).cwiseAbs().maxCoeff());
  EXPECT_GT(sup, 1e-3);
}

}  // namespace
}  // namespace popsim
