// The exact simulator's protocol and payoff kernels against the plain definitions in
// model/protocols/*.hpp and model/game.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "popsim/agents/detail/payoff_kernels.hpp"
#include "popsim/agents/detail/rate_kernels.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

// A point of X_ext (sum <= 1) and payoffs with a few exact ties, to exercise the tie handling.
void random_state(Engine& engine, Index n, Vector& x, Vector& p) {
  x.resize(n);
  p.resize(n);
  for (Index k = 0; k < n; ++k) x[k] = exponential1(engine);
  x *= (0.2 + 0.8 * uniform01(engine)) / x.sum();
  for (Index k = 0; k < n; ++k) p[k] = 2.0 * uniform01(engine) - 1.0;
  if (n > 2) p[n - 1] = p[0];
}

template <class Model>
void check_against_protocol(const Model& model, Index n, int trials) {
  const Protocol protocol{model};
  auto kernel = make_rate_kernel(model, n);
  Engine engine = stream(11, static_cast<std::uint64_t>(n));
  Vector x, p;
  std::vector<double> raw(static_cast<std::size_t>(n));
  for (int trial = 0; trial < trials; ++trial) {
    random_state(engine, n, x, p);
    kernel.compute(n, x, p, raw.data());
    const double scale = kernel.scale();
    const Matrix probabilities = protocol.switch_probabilities(x, p);
    for (Index i = 0; i < n; ++i) {
      ASSERT_NEAR(scale * raw[i], probabilities.row(i).sum(), 1e-12) << "i = " << i;
      // The middle of j's slice of [0, r_i), in raw units, must select j.
      double below = 0.0;
      for (Index j = 0; j < n; ++j) {
        const double width = probabilities(i, j);
        if (width > 1e-12) {
          const double u = (below + 0.5 * width) / scale;
          ASSERT_EQ(kernel.destination(n, i, u, x, p), j) << i << " -> " << j;
        }
        below += width;
      }
    }
  }
}

class RateKernels : public ::testing::TestWithParam<Index> {};

TEST_P(RateKernels, SmithMatchesTheProtocolMatrix) {
  check_against_protocol(Smith{0.05}, GetParam(), 50);
}
TEST_P(RateKernels, BnnMatchesTheProtocolMatrix) {
  check_against_protocol(Bnn{0.05}, GetParam(), 50);
}
TEST_P(RateKernels, PairwiseMatchesTheProtocolMatrix) {
  check_against_protocol(Pairwise{0.3}, GetParam(), 50);
}
TEST_P(RateKernels, LogitMatchesTheProtocolMatrix) {
  check_against_protocol(Logit{0.2}, GetParam(), 50);
}
TEST_P(RateKernels, SmithPowerMatchesTheProtocolMatrix) {
  check_against_protocol(SmithPower{0.05, 2.0}, GetParam(), 50);
  check_against_protocol(SmithPower{0.05, 1.5}, GetParam(), 50);
}

// 3 and 7 take the direct double loop, 9 and 40 the sorted suffix sums.
INSTANTIATE_TEST_SUITE_P(Sizes, RateKernels, ::testing::Values(3, 7, 9, 40));

// Payoffs spread over many orders of magnitude, with ties, for the sorted paths (n > 8): every
// weight must equal the plain sum of its non-negative terms to rounding relative to itself (3 n
// ulps: each of the n - 1 steps of the running sum rounds twice), be exactly 0 where no payoff of
// positive weight is higher, and a positive weight must never select the agent's own strategy.
template <class Model, class Weight>
void check_wide_payoffs(const Model& model, const Vector& x, const Vector& p, Weight&& weight) {
  const Index n = p.size();
  auto kernel = make_rate_kernel(model, n);
  std::vector<double> raw(static_cast<std::size_t>(n));
  kernel.compute(n, x, p, raw.data());
  for (Index i = 0; i < n; ++i) {
    double plain = 0.0;
    for (Index j = 0; j < n; ++j) plain += weight(j) * std::max(p[j] - p[i], 0.0);
    const double w = raw[static_cast<std::size_t>(i)];
    if (plain == 0.0) {
      ASSERT_EQ(w, 0.0) << "i = " << i << ": nobody better, yet a weight";
      continue;
    }
    ASSERT_NEAR(w, plain, 3.0 * static_cast<double>(n) * 1.2e-16 * plain) << "i = " << i;
    for (double u : {0.0, 0.5 * w, std::nextafter(w, 0.0)}) {
      const Index to = kernel.destination(n, i, u, x, p);
      ASSERT_NE(to, i) << "u = " << u;
      ASSERT_GT(p[to], p[i]) << "u = " << u;
    }
  }
}

Vector wide_payoffs(Engine& engine, Index n) {
  Vector p(n);
  for (Index k = 0; k < n; ++k) {
    const double magnitude = std::pow(10.0, std::floor(60.0 * uniform01(engine)) - 30.0);
    p[k] = (uniform01(engine) < 0.5 ? -1.0 : 1.0) * magnitude * (1.0 + uniform01(engine));
  }
  for (Index k = 0; k + 3 < n; k += 4) p[k + 3] = p[k];  // ties
  return p;
}

TEST(RateKernels, SortedSumsAreExactForPayoffsOfEveryMagnitude) {
  Engine engine = stream(29, 0);
  for (const Index n : {Index{12}, Index{40}}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Vector p = wide_payoffs(engine, n);
      Vector x(n);
      for (Index k = 0; k < n; ++k) x[k] = uniform01(engine) < 0.2 ? 0.0 : exponential1(engine);
      x /= x.sum();
      check_wide_payoffs(Smith{1e-40}, x, p, [](Index) { return 1.0; });
      check_wide_payoffs(Pairwise{1e-40}, x, p, [&](Index j) { return x[j]; });
    }
  }
}

TEST(RateKernels, TiedTopPayoffsGiveNoSwitchInTheSortedPath) {
  // Seven strategies tied at the top: summing six copies of 1.1791870367106104e18 and
  // subtracting six times the seventh leaves 1024, not 0.
  Vector p = Vector::Constant(12, -3.0);
  for (Index k = 0; k < 7; ++k) p[k] = 1.1791870367106104e18;
  const Vector x = Vector::Constant(12, 1.0 / 12.0);
  check_wide_payoffs(Smith{1e-19}, x, p, [](Index) { return 1.0; });
  check_wide_payoffs(Pairwise{1e-19}, x, p, [&](Index j) { return x[j]; });
}

template <class Kernel>
void check_incremental_payoffs(const Game& game, Kernel kernel, Count population) {
  const Index n = game.size();
  Engine engine = stream(5, 0);
  CountVector counts = CountVector::Constant(n, population / n);
  kernel.reset(n, counts.data());
  for (int step = 0; step < 20000; ++step) {
    const Index k = static_cast<Index>(uniform01(engine) * static_cast<double>(n));
    const int delta = (counts[k] > 0 && uniform01(engine) < 0.5) ? -1 : +1;
    counts[k] += delta;
    kernel.change(n, k, counts[k], delta);
  }
  const Vector x = counts.cast<double>() / static_cast<double>(population);
  const Vector direct = game.payoff(x);
  // 20000 increments of size ~|A|/N: the rounding drift stays far below 1e-12.
  EXPECT_LT((kernel.p() - direct).cwiseAbs().maxCoeff(), 1e-12);
  kernel.reset(n, counts.data());
  EXPECT_EQ(kernel.p(), direct);  // reset is the same computation as Game::payoff
}

TEST(PayoffKernels, LinearIncrementsMatchDirectEvaluation) {
  const Game game = Game::rps(1.0, 2.0);
  check_incremental_payoffs(game, make_payoff_kernel(std::get<LinearGame>(game.model()), 999), 999);
}

TEST(PayoffKernels, CongestionIncrementsMatchDirectEvaluation) {
  const Game game = Game::congestion((Vector(3) << 1.0, 0.5, 0.2).finished(),
                                     (Vector(3) << 2.0, 3.0, 1.0).finished(), 2.0);
  check_incremental_payoffs(game, make_payoff_kernel(std::get<CongestionGame>(game.model()), 1001),
                            1001);
}

TEST(PayoffKernels, CallableGamesAreEvaluatedAtEveryChange) {
  const Matrix A = std::get<LinearGame>(Game::rps(1.0, 2.0).model()).A;
  const Game game = Game::callable(3, [A](const Vector& x, Vector& p) { p = A * x; });
  check_incremental_payoffs(game, make_payoff_kernel(std::get<CallableGame>(game.model()), 999),
                            999);
}

}  // namespace
}  // namespace popsim
