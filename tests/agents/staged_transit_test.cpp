// Counted stages for exponential and Erlang transit times (StagedTransit): which delays take
// the store, and that the trips it produces have the Erlang law and its renewal residual.
// Statistical checks use fixed seeds and a one-sample Kolmogorov-Smirnov bound at level 1e-3
// (1.95 / sqrt(M) for M arrivals: the asymptotic critical value; with independent trips of
// different departure times the statistic is stochastically no larger than for i.i.d. ones).
#include "popsim/agents/detail/staged_transit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "popsim/core/random.hpp"

namespace popsim {
namespace {

Delays with_law(const TransitLaw& law) {
  Delays delays = Delays::abs_diff(3, 1.0);
  delays.law = law;
  return delays;
}

// sup |empirical CDF of `times` - cdf|.
double ks_distance(std::vector<double> times, const std::function<double(double)>& cdf) {
  std::sort(times.begin(), times.end());
  const auto m = static_cast<double>(times.size());
  double d = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double f = cdf(times[k]);
    d = std::max({d, std::abs(static_cast<double>(k + 1) / m - f),
                  std::abs(static_cast<double>(k) / m - f)});
  }
  return d;
}

double ks_bound(std::size_t m) {
  return 1.95 / std::sqrt(static_cast<double>(m));
}

// P(Erlang(k stages of rate `rate`) <= t) = 1 - e^-x sum_{n < k} x^n / n!, x = rate t (the
// closed form: the mixture below evaluates it millions of times); checked against Boost.Math.
double erlang_cdf(int k, double rate, double t) {
  if (t <= 0.0) return 0.0;
  const double x = rate * t;
  double term = 1.0, sum = 1.0;
  for (int n = 1; n < k; ++n) sum += term *= x / n;
  return 1.0 - std::exp(-x) * sum;
}

TEST(StagedTransit, ErlangCdfOfTheTestsIsBoostsGammaP) {
  for (int k : {1, 3, 4})
    for (double t : {0.1, 1.0, 2.5, 7.0})
      EXPECT_NEAR(erlang_cdf(k, 1.5, t), boost::math::gamma_p(static_cast<double>(k), 1.5 * t),
                  1e-13);
}

TEST(StagedTransit, TakesExponentialAndErlangLawsOfFewStages) {
  EXPECT_TRUE(StagedTransit::fits(with_law(TransitLaw::exponential())));
  EXPECT_TRUE(StagedTransit::fits(with_law(TransitLaw::erlang(4))));
  EXPECT_TRUE(StagedTransit::fits(with_law(TransitLaw::erlang(StagedTransit::kMaxStages))));
  EXPECT_FALSE(StagedTransit::fits(with_law(TransitLaw::erlang(StagedTransit::kMaxStages + 1))));
  EXPECT_FALSE(StagedTransit::fits(with_law(TransitLaw::lognormal(0.5))));
  EXPECT_FALSE(StagedTransit::fits(with_law(TransitLaw::fixed())));
  Delays mixed = with_law(TransitLaw::erlang(4));
  mixed.pair_laws.push_back({0, 2, TransitLaw::fixed()});
  EXPECT_FALSE(StagedTransit::fits(mixed)) << "a fixed pair among chains keeps the heap";
  mixed.pair_laws.back().law = TransitLaw::exponential();
  EXPECT_TRUE(StagedTransit::fits(mixed));
  // A forbidden move's law does not matter.
  Delays forbidden = with_law(TransitLaw::erlang(2));
  forbidden.pair_laws.push_back({1, 0, TransitLaw::lognormal(0.5)});
  forbidden.forbid(1, 0);
  EXPECT_TRUE(StagedTransit::fits(forbidden));
  // More distinct stage rates k / mean than the per-event scan allows.
  Matrix d = Matrix::Zero(6, 6);
  for (Index j = 0; j < 6; ++j)
    for (Index i = 0; i < 6; ++i)
      if (i != j) d(j, i) = 1.0 + 0.1 * static_cast<double>(6 * j + i);
  Delays many = Delays::matrix(d);
  many.law = TransitLaw::exponential();
  EXPECT_FALSE(StagedTransit::fits(many));
}

// Agents depart on every pair at staggered times while earlier ones complete their stages:
// every arrival time follows the mixture of the departures' Erlang laws, the pairs keep their
// counts, and each trip takes exactly k - 1 stage steps before its arrival.
TEST(StagedTransit, TripsHaveTheErlangLaw) {
  const int k = 4;
  const Delays delays = with_law(TransitLaw::erlang(k));
  Engine rng = stream(17, 0);
  StagedTransit store(delays, rng);
  ASSERT_EQ(store.queues(), 6);
  EXPECT_EQ(store.queue_of(0, 0), StagedTransit::kNoQueue);
  const int per_queue = 2000;
  const double spacing = 1e-3;
  std::vector<std::vector<double>> arrivals(6);
  std::vector<Count> departed(6, 0);
  const auto arrive_until = [&](double t) {
    while (store.next_time() <= t) {
      const double at = store.next_time();
      const int queue = store.complete_stage();
      if (queue != StagedTransit::kNoQueue) arrivals[static_cast<std::size_t>(queue)].push_back(at);
    }
  };
  for (int a = 0; a < per_queue; ++a)
    for (int q = 0; q < 6; ++q) {
      const double t = spacing * static_cast<double>(6 * a + q);
      arrive_until(t);
      store.depart(q, t);
      ++departed[static_cast<std::size_t>(q)];
      Count on_road = 0;
      for (int p = 0; p < 6; ++p) {
        const auto held = departed[static_cast<std::size_t>(p)] -
                          static_cast<Count>(arrivals[static_cast<std::size_t>(p)].size());
        ASSERT_EQ(store.size(p), held);
        on_road += held;
      }
      ASSERT_EQ(store.total(), on_road);
    }
  CountVector to;
  store.in_transit_to(to);
  EXPECT_EQ(to.sum(), store.total());
  arrive_until(std::numeric_limits<double>::max());
  EXPECT_EQ(store.total(), 0);
  EXPECT_EQ(store.next_time(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(store.stage_steps(), static_cast<std::uint64_t>((k - 1) * 6 * per_queue));
  for (int q = 0; q < 6; ++q) {
    const double mean = delays.d(store.from(q), store.to(q));
    const auto& times = arrivals[static_cast<std::size_t>(q)];
    ASSERT_EQ(times.size(), static_cast<std::size_t>(per_queue));
    const double d = ks_distance(times, [&](double t) {
      double f = 0.0;
      for (int a = 0; a < per_queue; ++a)
        f += erlang_cdf(k, k / mean, t - spacing * static_cast<double>(6 * a + q));
      return f / per_queue;
    });
    EXPECT_LT(d, ks_bound(times.size())) << "pair " << q;
  }
}

// Agents found on the road at t = 0 are each in a uniformly drawn stage: the remaining time is
// the renewal residual, a mixture of Erlang laws of 1..k stages with equal weights.
TEST(StagedTransit, AgentsOnTheRoadHaveTheRenewalResidual) {
  const int k = 3;
  const Delays delays = with_law(TransitLaw::erlang(k));
  Engine rng = stream(17, 1);
  StagedTransit store(delays, rng);
  const int q = store.queue_of(0, 2);  // mean 2
  const Count m = 20000;
  store.start_in_transit(q, m);
  EXPECT_EQ(store.size(q), m);
  std::vector<double> times;
  while (store.total() > 0) {
    const double at = store.next_time();
    if (store.complete_stage() == q) times.push_back(at);
  }
  ASSERT_EQ(times.size(), static_cast<std::size_t>(m));
  const double rate = k / 2.0;
  const double d = ks_distance(times, [&](double t) {
    double f = 0.0;
    for (int stages = 1; stages <= k; ++stages) f += erlang_cdf(stages, rate, t);
    return f / k;
  });
  EXPECT_LT(d, ks_bound(times.size()));
}

}  // namespace
}  // namespace popsim
