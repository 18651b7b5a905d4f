// The mean field with agents already in transit at t = 0 (initial.y): with nobody switching (a
// game in which every strategy pays the same: Smith's rates [p_i - p_j]+ are all 0) x_i(t) rises by
// exactly the arrivals' distribution function, the renewal residual of each move into i
// (docs/scenario.md, "Agents already on the road"), which is derived here by hand for fixed, Erlang
// and uniform laws; with revisions, x + y stays 1 to rounding and y at t = 0 is initial.y.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <functional>
#include <string>

#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

const Vector kX0 = Eigen::Vector3d(0.5, 0.25, 0.15);
const Vector kY0 = Eigen::Vector3d(0.04, 0.02, 0.04);

// The paper's RPS with abs_diff delays (d_ji = |i - j|) of the given law, Smith at rho = 0.25,
// started with x = kX0 in the game and y = kY0 on the road, at rate 1; `switching` false: the
// zero game instead, where nobody ever switches.
Problem on_the_road(const TransitLaw& law, bool switching, double horizon = 4.0) {
  Problem problem;
  if (!switching) problem.game = Game::matrix(Matrix::Zero(3, 3), Vector::Zero(3));
  problem.time.horizon = horizon;
  problem.time.output_step = 0.05;
  Population& p = problem.populations.front();
  p.protocol = Protocol{Smith{0.25}};
  p.delays.law = law;
  p.x0 = kX0;
  p.y0 = kY0;
  return problem;
}

// With nobody switching: x_i(t) = x_i(0) + y_i * (the mean over the two moves into i of the
// residual's distribution function G_d(t) of a trip of mean d). Into 0: from 1 (d = 1), 2 (d = 2);
// into 1: from 0 and 2 (both d = 1); into 2: from 0 (d = 2) and 1 (d = 1).
void expect_arrivals(const Trajectory& path, const std::function<double(double, double)>& G,
                     double tolerance) {
  for (Index r = 0; r < path.rows(); ++r) {
    const double t = path.time(r);
    const Vector expected =
        kX0 + Eigen::Vector3d(kY0[0] * 0.5 * (G(1.0, t) + G(2.0, t)), kY0[1] * G(1.0, t),
                              kY0[2] * 0.5 * (G(2.0, t) + G(1.0, t)));
    for (Index i = 0; i < 3; ++i)
      ASSERT_NEAR(path.x(r)[i], expected[i], tolerance) << "x_" << i << " at t = " << t;
    ASSERT_NEAR(path.x(r).sum() + path.y(r).sum(), 1.0, 1e-14) << "t = " << t;
  }
}

MeanfieldResult solve(const Problem& problem, bool chain_trick = true) {
  MeanfieldOptions options = meanfield_options(problem, MeanfieldSpec{0.01});
  options.chain_trick = chain_trick;
  return solve_meanfield(problem, options);
}

TEST(MeanfieldInitialTransit, FixedDelaysDeliverUniformlyOverTheTrip) {
  // Uniform on (0, d]: G_d(t) = min(t, d) / d. The arrival rates are piecewise constant and
  // their jumps (t = 1, 2) are step boundaries: exact up to rounding.
  const MeanfieldResult result = solve(on_the_road(TransitLaw::fixed(), false));
  EXPECT_EQ(result.path.y(0), kY0);
  expect_arrivals(
      result.path, [](double d, double t) { return std::min(t, d) / d; }, 1e-14);
  EXPECT_NEAR(result.path.y(result.path.rows() - 1).sum(), 0.0, 1e-15);  // all in by t = 2
}

TEST(MeanfieldInitialTransit, ErlangChainsStartWithEqualStages) {
  // An Erlang law of k stages of rate k / d, found under way: each stage equally likely, and
  // from stage s on the remaining time is Erlang(k - s + 1), so
  // G_d(t) = (1/k) sum_{m=1..k} P(Erlang(m, k/d) <= t). With nobody departing the chains only
  // decay, which their exact propagator does to rounding (measured 6.7e-16; 1e-9 when the
  // stages took Runge-Kutta steps).
  constexpr int k = 4;
  const auto G = [](double d, double t) {
    double sum = 0.0;
    for (int m = 1; m <= k; ++m) sum += boost::math::gamma_p(m, k * t / d);
    return sum / k;
  };
  const MeanfieldResult chain = solve(on_the_road(TransitLaw::erlang(k), false));
  EXPECT_EQ(chain.path.y(0), kY0);
  expect_arrivals(chain.path, G, 1e-14);
  // The quadrature path delivers the residual of its discretised law: second order in h.
  const MeanfieldResult quadrature = solve(on_the_road(TransitLaw::erlang(k), false), false);
  expect_arrivals(quadrature.path, G, 2e-4);
}

TEST(MeanfieldInitialTransit, UniformLawByQuadratureFollowsTheResidual) {
  // Uniform on [a, b] = d [1 - s, 1 + s]: G_d(t) = (1/d) integral_0^t P(T > r) dr, i.e.
  // t / d before a, then t / d - (t - a)^2 / (2 d (b - a)) up to b, then 1. The quadrature of
  // step 0.01 is second order: 2e-4 leaves room for its error (measured 3e-5), not for another
  // residual (uniform over (0, d] differs by 0.1 around t = d).
  const double spread = 0.5;
  const auto G = [spread](double d, double t) {
    const double a = d * (1.0 - spread), b = d * (1.0 + spread);
    const double u = std::min(t, b);
    const double over = u > a ? (u - a) * (u - a) / (2.0 * (b - a)) : 0.0;
    return std::min(1.0, (u - over) / d);
  };
  const MeanfieldResult result = solve(on_the_road(TransitLaw::uniform(spread), false));
  expect_arrivals(result.path, G, 2e-4);
  EXPECT_NEAR(result.path.y(result.path.rows() - 1).sum(), 0.0, 1e-15);  // all in by t = 3
}

TEST(MeanfieldInitialTransit, MassStaysExactWhileAgentsRevise) {
  for (const TransitLaw& law :
       {TransitLaw::fixed(), TransitLaw::erlang(3), TransitLaw::lognormal(0.7)}) {
    const MeanfieldResult result = solve(on_the_road(law, true, 20.0));
    EXPECT_EQ(result.path.y(0), kY0) << law.describe();
    for (Index r = 0; r < result.path.rows(); ++r)
      ASSERT_NEAR(result.path.x(r).sum() + result.path.y(r).sum(), 1.0, 1e-13)
          << law.describe() << " at t = " << result.path.time(r);
  }
}

// initial.y_arrival: the travellers to i are a point mass at t_a(i). A step ends on t_a and the
// mass joins the game after it, so with nobody switching x_i is x_i(0) before t_a and
// x_i(0) + y_i from t_a on (the row at t_a shows them arrived), to rounding, on every path: the
// fixed-delay history, a chain (Erlang), the quadrature (uniform, and Erlang without the chain
// trick). 0.573 is no point of the step grid (h = 0.01) nor of the output grid (0.05).
TEST(MeanfieldInitialTransit, ArrivalTimesArePointMassesOnEveryPath) {
  const Vector arrival = Eigen::Vector3d(1.55, 0.573, 0.95);
  for (const bool chain_trick : {true, false})
    for (const TransitLaw& law :
         {TransitLaw::fixed(), TransitLaw::erlang(4), TransitLaw::uniform(0.5)}) {
      Problem problem = on_the_road(law, false);
      problem.populations[0].y_arrival = arrival;
      const MeanfieldResult result = solve(problem, chain_trick);
      const std::string what = law.describe() + (chain_trick ? "" : " by quadrature");
      EXPECT_EQ(result.path.y(0), kY0) << what;
      for (Index r = 0; r < result.path.rows(); ++r) {
        const double t = result.path.time(r);
        for (Index i = 0; i < 3; ++i) {
          const bool arrived = t >= arrival[i];
          ASSERT_NEAR(result.path.x(r)[i], kX0[i] + (arrived ? kY0[i] : 0.0), 1e-15)
              << what << ": x_" << i << " at t = " << t;
          ASSERT_NEAR(result.path.y(r)[i], arrived ? 0.0 : kY0[i], 1e-15)
              << what << ": y_" << i << " at t = " << t;
        }
      }
    }
}

// With revisions: the mass stays exact, and x_1 jumps by y_1 = 0.02 at t_a = 0.55 and there
// only: over the output step (0.01) that ends there it rises by y_1 plus what revisions move in
// 0.01 (at most lambda * 0.01 = 0.01, a few 1e-4 here), over the steps around it by no more.
TEST(MeanfieldInitialTransit, ArrivalTimesWhileAgentsRevise) {
  for (const TransitLaw& law : {TransitLaw::fixed(), TransitLaw::erlang(3)}) {
    Problem problem = on_the_road(law, true, 3.0);
    problem.time.output_step = 0.01;
    problem.populations[0].y_arrival = Eigen::Vector3d(2.0, 0.55, 1.0);
    const MeanfieldResult result = solve(problem);
    for (Index r = 0; r < result.path.rows(); ++r)
      ASSERT_NEAR(result.path.x(r).sum() + result.path.y(r).sum(), 1.0, 1e-13)
          << law.describe() << " at t = " << result.path.time(r);
    const Index at = 55;
    ASSERT_NEAR(result.path.time(at), 0.55, 1e-15);
    const auto rise = [&](Index r) { return result.path.x(r)[1] - result.path.x(r - 1)[1]; };
    EXPECT_NEAR(rise(at), kY0[1], 2e-3) << law.describe();
    EXPECT_LT(std::abs(rise(at - 1)), 2e-3) << law.describe();
    EXPECT_LT(std::abs(rise(at + 1)), 2e-3) << law.describe();
    EXPECT_NEAR(result.path.y(at - 1)[1] - result.path.y(at)[1], kY0[1], 2e-3) << law.describe();
  }
}

TEST(MeanfieldInitialTransit, NobodyInTransitIsTheRunWithoutInitialY) {
  // initial.y of zeros is the run without it, bit for bit.
  Problem with = on_the_road(TransitLaw::fixed(), true, 10.0);
  with.populations[0].x0 = Eigen::Vector3d(0.6, 0.3, 0.1);
  with.populations[0].y0 = Vector::Zero(3);
  Problem without = with;
  without.populations[0].y0 = Vector();
  const MeanfieldResult a = solve(with), b = solve(without);
  ASSERT_EQ(a.path.rows(), b.path.rows());
  for (Index r = 0; r < a.path.rows(); ++r) ASSERT_EQ(a.path.x(r), b.path.x(r));
}

}  // namespace
}  // namespace popsim
