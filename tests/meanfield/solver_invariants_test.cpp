// Invariants of the mean-field solver: conservation of mass, non-negative transit, agreement
// with the classical Smith ODE when nothing is delayed, arrivals at the rate of departure, the
// output grid, and clear failures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/storage.hpp"
#include "popsim/scenario/run.hpp"
#include "test_scenarios.hpp"

namespace popsim {
namespace {

using testing::four_strategy_nongrid;
using testing::paper_scenario;

void expect_conserved(const MeanfieldResult& r, const Scenario& s) {
  const double total = s.populations[0].x0.sum();
  ASSERT_GT(r.path.rows(), 1);
  double worst = 0.0, lowest = std::numeric_limits<double>::infinity();
  for (Index row = 0; row < r.path.rows(); ++row) {
    worst = std::max(worst, std::abs(r.path.x(row).sum() + r.path.y(row).sum() - total));
    lowest = std::min(lowest, r.path.y(row).minCoeff());
  }
  EXPECT_LE(worst, 1e-12) << s.name;  // the bound; rounding alone is ~1e-14
  EXPECT_GE(lowest, 0.0) << s.name;   // rounding-level negatives are written as 0
}

// Also across rate changes, with delays on the step grid and off it.
TEST(MeanfieldInvariants, MassIsConservedAndTransitNonNegative) {
  Scenario tuned_nongrid = four_strategy_nongrid(100.0);
  tuned_nongrid.populations[0].rate =
      Algorithm1Spec{.M = 0.02};  // small enough for 5 updates in the horizon
  for (Scenario s :
       {paper_scenario(1.0, 100.0), paper_scenario(0.5, 100.0), testing::paper_fig3(100000, 100.0),
        four_strategy_nongrid(100.0), tuned_nongrid}) {
    const MeanfieldResult r = solve_meanfield(s);
    expect_conserved(r, s);
    if (const auto* paper = std::get_if<Algorithm1Spec>(&s.populations[0].rate);
        paper && paper->M) {
      EXPECT_GE(r.lambda_updates.size(), 5u);
    }
  }
}

// Where the flows into a strategy stop, its share in transit is written as 0, never as the
// -2e-21 that rounding leaves in the running sum; mass stays conserved to 1e-12 all the same.
TEST(MeanfieldInvariants, StoppedFlowsLeaveNoNegativeTransit) {
  for (const Protocol& protocol : {Protocol{Smith{0.05}}, Protocol{Pairwise{0.2}},
                                   Protocol{Bnn{0.08}}, Protocol{Logit{0.05}}}) {
    const Scenario s = testing::four_sites(protocol);
    const MeanfieldResult r = solve_meanfield(s);
    expect_conserved(r, s);
    for (Index row = 0; row < r.path.rows(); ++row)
      ASSERT_GE(r.path.y(row).minCoeff(), 0.0) << protocol.kind() << " at t = " << r.path.time(row);
  }
}

// Every protocol, with delays off the step grid and a step longer than the smallest delay
// (which the solver then uses as its step).
TEST(MeanfieldInvariants, AnyProtocolConservesMassAndConverges) {
  for (const Protocol& protocol :
       {Protocol{Bnn{0.1}}, Protocol{Pairwise{0.4}}, Protocol{Logit{0.3}}}) {
    Scenario s = four_strategy_nongrid(20.0);
    s.populations[0].protocol = protocol;
    s.populations[0].delays.d(1, 3) = 0.0037;  // shorter than the step 0.01
    s.populations[0].delays.d(2, 0) = 0.0;     // an instant switch
    const MeanfieldResult coarse = testing::solve_with_step(s, 0.01);
    const MeanfieldResult fine = testing::solve_with_step(s, 0.005);
    expect_conserved(coarse, s);
    // Fourth order: halving the step changes the path by about 15/16 of the coarse error.
    EXPECT_LE(testing::max_difference(coarse.path, fine.path), 1e-9) << protocol.kind();
  }
}

// An independent integration of the classical Smith ODE x' = lambda V(x, F(x)): adaptive
// Dormand-Prince 5(4), stepping exactly onto every output time.
class DormandPrince {
 public:
  DormandPrince(const Game& game, double rho, double lambda)
      : game_(game), rho_(rho), lambda_(lambda) {}

  Vector field(const Vector& x) const {
    return lambda_ * smith_vector_field(x, game_.payoff(x), rho_);
  }

  void advance(Vector& x, double t0, double t1, double tolerance) const {
    static constexpr double c[7][6] = {
        {},
        {1.0 / 5},
        {3.0 / 40, 9.0 / 40},
        {44.0 / 45, -56.0 / 15, 32.0 / 9},
        {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
        {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
        {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
    static constexpr double e[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                                    -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
    double t = t0, h = std::min(1e-3, t1 - t0);
    while (t < t1) {
      h = std::min(h, t1 - t);
      Vector k[7];
      k[0] = field(x);
      for (int s = 1; s < 7; ++s) {
        Vector stage = x;
        for (int j = 0; j < s; ++j) stage += h * c[s][j] * k[j];
        k[s] = field(stage);
      }
      Vector next = x, error = Vector::Zero(x.size());
      for (int j = 0; j < 6; ++j) next += h * c[6][j] * k[j];  // fifth order (k[6] is FSAL)
      for (int j = 0; j < 7; ++j) error += h * e[j] * k[j];
      const double err = error.cwiseAbs().maxCoeff() / tolerance;
      if (err <= 1.0) {
        t = (t1 - t - h <= 0.0) ? t1 : t + h;
        x = next;
      }
      h *= std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
    }
  }

 private:
  const Game& game_;
  double rho_, lambda_;
};

TEST(MeanfieldInvariants, WithoutDelaysItIsTheSmithOde) {
  Scenario s = paper_scenario(1.0, 30.0);
  s.populations[0].delays = Delays::none(3);
  const MeanfieldResult r = testing::solve_with_step(s, 0.01);
  const DormandPrince reference(s.game, 0.25, 1.0);
  Vector x = s.populations[0].x0;
  double worst = 0.0;
  for (Index row = 1; row < r.path.rows(); ++row) {
    reference.advance(x, r.path.time(row - 1), r.path.time(row), 1e-14);
    worst = std::max(worst, (r.path.x(row) - x).cwiseAbs().maxCoeff());
    EXPECT_EQ(r.path.y(row).sum(), 0.0);
  }
  EXPECT_LE(worst, 1e-10);  // measured: 6e-12, mostly the reference's own error
}

// Rows at exactly t = m * output_step, as the user's decimals (0.3, not 0.30000000000000004),
// also when the output step is not a multiple of the integration step.
TEST(MeanfieldInvariants, RowsSitOnTheOutputGrid) {
  Scenario s = paper_scenario(1.0, 2.0);
  s.time.output_step = 0.25;
  s.meanfield.step = 0.03;
  const MeanfieldResult r = solve_meanfield(s);
  ASSERT_EQ(r.path.rows(), 9);
  for (Index row = 0; row < r.path.rows(); ++row)
    EXPECT_EQ(r.path.time(row), 0.25 * static_cast<double>(row));
  s.time.output_step = 0.1;
  const MeanfieldResult tenth = solve_meanfield(s);
  EXPECT_EQ(tenth.path.time(3), 0.3);
  EXPECT_EQ(tenth.path.time(20), 2.0);
}

// A payoff map that is not finite: refused up front when the game itself says so (game.A);
// when it only shows while solving, the failure names the time and the state.
TEST(MeanfieldInvariants, NonFinitePayoffFailsWithTimeAndState) {
  Scenario s = paper_scenario(1.0, 5.0);
  Matrix A = Matrix::Zero(3, 3);
  A(2, 0) = std::numeric_limits<double>::infinity();
  s.game = Game::matrix(A, Vector::Zero(3));
  try {
    solve_meanfield(s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "game.A");
  }
  try {
    solve_meanfield(s, meanfield_options(s, s.meanfield));  // the solver without the checks
    FAIL() << "expected a RuntimeFailure";
  } catch (const RuntimeFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t = 0"), std::string::npos) << what;
    EXPECT_NE(what.find("x = (0.6, 0.3, 0.1)"), std::string::npos) << what;
  }
}

// A stop request (SIGINT; Ctrl-C in the Python module) ends the solve with Interrupted; the
// request is cleared by whoever made it, and the next solve runs in full.
TEST(MeanfieldInvariants, StopRequestInterruptsAndClears) {
  const Scenario s = paper_scenario(1.0, 5.0);
  request_stop();
  EXPECT_THROW(solve_meanfield(s), Interrupted);
  clear_stop_request();
  EXPECT_EQ(solve_meanfield(s).path.rows(), 51);
}

// Converged to the equilibrium, p_j - p_i is rounding noise whose sign flips are no kinks: the
// steps stay on the grid (a regression: they used to shrink to the kink tolerance).
TEST(MeanfieldInvariants, AtAnEquilibriumRoundingIsNoKink) {
  Scenario s = paper_scenario(1.0, 1000.0);
  s.populations[0].delays = Delays::none(3);
  const MeanfieldResult r = solve_meanfield(s);
  EXPECT_LT(r.stats.steps, 101000);  // 100000 grid steps plus one per kink
  EXPECT_LT(r.stats.rejected, 1000);
  EXPECT_LT((r.path.x(r.path.rows() - 1) - Vector::Constant(3, 1.0 / 3.0)).norm(), 1e-12);
}

TEST(MeanfieldInvariants, InconsistentInputIsAnInputError) {
  Scenario s = paper_scenario(1.0);
  s.populations[0].x0 = Vector::Constant(2, 0.5);
  EXPECT_THROW(solve_meanfield(s), InputError);
  s = paper_scenario(1.0);
  s.populations[0].delays.d(0, 1) = -1.0;
  EXPECT_THROW(solve_meanfield(s), InputError);
  s = paper_scenario(1.0);
  s.meanfield.step = 0.0;
  EXPECT_THROW(solve_meanfield(s), InputError);
  s = paper_scenario(1.0);
  s.populations[0].delays.d(0, 1) = 1e-9;  // steps of 1e-9 over t <= 30: refused, not run for hours
  try {
    solve_meanfield(s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "delays.d");
  }
}

}  // namespace
}  // namespace popsim
