// RateBound (the thinning bound of ExactEngine) is an upper bound on the exact Smith and
// pairwise total rate: random linear and congestion games, random counts, long random
// sequences of arrivals (and some departures) without a recomputation, the exact total (the
// double sum from the payoffs) <= the bound after each change. A bound that grows too little
// is exceeded on the same sequences: the check can fail.
#include "popsim/agents/detail/rate_bound.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "popsim/agents/detail/payoff_kernels.hpp"
#include "popsim/core/random.hpp"

namespace popsim {
namespace {

// rho W (Smith) or rho V / S (pairwise) from the payoffs, the definitions' double sums.
template <bool Pairwise>
double exact_rate(double rho, const CountVector& c, const Vector& p) {
  double total = 0.0, in_game = 0.0;
  for (Index i = 0; i < c.size(); ++i) {
    in_game += static_cast<double>(c[i]);
    for (Index j = 0; j < c.size(); ++j) {
      const double gain = std::max(p[j] - p[i], 0.0);
      total += static_cast<double>(c[i]) * (Pairwise ? static_cast<double>(c[j]) : 1.0) * gain;
    }
  }
  if (!Pairwise) return rho * total;
  return in_game > 0.0 ? rho * total / in_game : 0.0;
}

// A bound that grows by far too little (one gain step per newcomer): wrong, for the test that
// the check fails. (Leaving out only one of RateBound's two terms is not reliably caught: each
// term alone overestimates the growth on most steps.)
template <bool Pairwise>
class OnlyNewcomers {
 public:
  void start(double rate, double rho, double in_game, double spread) {
    rho_ = rho;
    spread_ = spread;
    weight_ = (Pairwise ? rate * in_game : rate) / rho;
    in_game_ = in_game;
  }
  void changed(int delta, double s, Index n) {
    spread_ += s;
    if (delta > 0) weight_ += Pairwise ? in_game_ * s : static_cast<double>(n - 1) * s;
    in_game_ += delta;
  }
  double rate() const { return Pairwise ? rho_ * weight_ / in_game_ : rho_ * weight_; }

 private:
  double rho_ = 0.0, weight_ = 0.0, in_game_ = 0.0, spread_ = 0.0;
};

struct Violations {
  int bound = 0;  // RateBound below the exact rate
  int wrong = 0;  // OnlyNewcomers below it
  int checks = 0;
};

// `rounds` runs of `steps` count changes from random counts (N agents, a random part of them in
// transit, arriving one by one; a departure with probability 1/5) on the payoff kernel `payoffs`.
template <bool Pairwise, class Payoffs>
Violations run(Payoffs payoffs, Index n, Count population, Engine& rng, int rounds, int steps) {
  Violations v;
  const double rho = 0.5 + uniform01(rng);
  for (int round = 0; round < rounds; ++round) {
    CountVector c = CountVector::Zero(n);
    Count in_transit = population;
    // Every other round starts with a handful of agents in the game, where the newcomers'
    // own gains are most of the increase (the wrong bound fails there).
    const double part = round % 2 == 0 ? 0.5 * static_cast<double>(population) : 5.0;
    const Count in_game = 1 + static_cast<Count>(uniform01(rng) * part);
    for (Count a = 0; a < in_game; ++a) {
      ++c[static_cast<Index>(uniform01(rng) * static_cast<double>(n)) % n];
      --in_transit;
    }
    payoffs.reset(n, c.data());
    const Vector& p = payoffs.p();
    RateBound<Pairwise> bound(rho);
    OnlyNewcomers<Pairwise> wrong;
    const double rate = exact_rate<Pairwise>(rho, c, p);
    bound.start(rate, static_cast<double>(c.sum()), p.maxCoeff() - p.minCoeff());
    wrong.start(rate, rho, static_cast<double>(c.sum()), p.maxCoeff() - p.minCoeff());
    for (int step = 0; step < steps && in_transit > 0; ++step) {
      const bool leave = uniform01(rng) < 0.2 && c.sum() > 1;
      Index k = static_cast<Index>(uniform01(rng) * static_cast<double>(n)) % n;
      if (leave)
        while (c[k] == 0) k = (k + 1) % n;
      const int delta = leave ? -1 : +1;
      c[k] += delta;
      in_transit -= delta;
      const double s = payoffs.change_bounded(n, k, c[k], delta);
      bound.changed(delta, s, n);
      wrong.changed(delta, s, n);
      const double exact = exact_rate<Pairwise>(rho, c, payoffs.p());
      v.bound += exact <= bound.rate() ? 0 : 1;
      v.wrong += exact <= wrong.rate() ? 0 : 1;
      ++v.checks;
    }
  }
  return v;
}

LinearGame random_linear(Index n, Engine& rng) {
  Matrix A(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) A(i, j) = 2.0 * uniform01(rng) - 1.0;
  return LinearGame{A, Vector::Zero(n)};
}

CongestionGame random_congestion(Index n, Engine& rng, bool shared) {
  Vector alpha(n), beta(n);
  for (Index i = 0; i < n; ++i) {
    alpha[i] = uniform01(rng);
    beta[i] = 0.5 + 2.0 * uniform01(rng);
  }
  std::vector<Index> resource;
  if (shared)
    for (Index i = 0; i < n; ++i) resource.push_back(i / 2);
  return CongestionGame{alpha, beta, 1.0 + uniform01(rng), resource};
}

template <bool Pairwise>
void expect_bounds_on_random_games() {
  Engine rng = stream(2026, Pairwise ? 1 : 0);
  Violations linear, congestion;
  for (int game = 0; game < 20; ++game) {
    const Index n = 4 + game % 14;
    const Count population = 50 + 40 * game;
    auto add = [](Violations& to, const Violations& v) {
      to.bound += v.bound;
      to.wrong += v.wrong;
      to.checks += v.checks;
    };
    add(linear, run<Pairwise>(LinearPayoffs(random_linear(n, rng), population), n, population, rng,
                              5, 400));
    add(congestion,
        run<Pairwise>(CongestionPayoffs(random_congestion(n, rng, game % 3 == 0), population), n,
                      population, rng, 5, 400));
  }
  EXPECT_GT(linear.checks, 10000);
  EXPECT_GT(congestion.checks, 10000);
  EXPECT_EQ(linear.bound, 0);
  EXPECT_EQ(congestion.bound, 0);
  // The wrong bound is exceeded.
  EXPECT_GT(linear.wrong, 10);
  EXPECT_GT(congestion.wrong, 10);
}

TEST(RateBound, BoundsSmithsTotalRateOnRandomGames) {
  expect_bounds_on_random_games<false>();
}

TEST(RateBound, BoundsPairwiseTotalRateOnRandomGames) {
  expect_bounds_on_random_games<true>();
}

// Ties (a game whose payoffs are all equal: W = 0 exactly) and steps of 0 (a constant column):
// the bound stays >= the exact 0 and the float slack keeps it above rounding.
TEST(RateBound, HoldsWithTiedPayoffsAndZeroSteps) {
  const Index n = 6;
  Engine rng = stream(7, 0);
  const LinearGame zero{Matrix::Constant(n, n, 0.3), Vector::Zero(n)};
  const Violations v = run<false>(LinearPayoffs(zero, 500), n, 500, rng, 10, 200);
  EXPECT_GT(v.checks, 1000);
  EXPECT_EQ(v.bound, 0);
}

}  // namespace
}  // namespace popsim
