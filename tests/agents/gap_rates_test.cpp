// GapRates (the Smith / pairwise rates in payoff order) against the plain sums: its total is
// sum_{i,j} c_i w_j [p_j - p_i]_+ (w_j = 1 for Smith, c_j for pairwise), the pairs it draws
// have exactly the probabilities c_i w_j [p_j - p_i]_+ / total (checked by sweeping u over
// [0, total): a pair owns at most one interval of u per gap between its payoffs, so a grid of
// K points measures its probability to 2 (n - 1) / K), and count changes and moved payoffs
// (reordering the ranks) give what a rebuild gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "popsim/agents/detail/gap_rates.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"

namespace popsim {
namespace {

struct State {
  CountVector c;
  Vector p;
};

// Random counts (some zero) and payoffs with exact ties.
State random_state(Engine& engine, Index n) {
  State s{CountVector(n), Vector(n)};
  for (Index k = 0; k < n; ++k) {
    s.c[k] = uniform01(engine) < 0.2 ? 0 : static_cast<Count>(50.0 * uniform01(engine));
    s.p[k] = uniform01(engine) < 0.2 && k > 0 ? s.p[k / 2] : 2.0 * uniform01(engine) - 1.0;
  }
  return s;
}

template <bool Pairwise>
double pair_weight(const State& s, Index i, Index j) {
  const double w = Pairwise ? static_cast<double>(s.c[j]) : 1.0;
  return static_cast<double>(s.c[i]) * w * std::max(0.0, s.p[j] - s.p[i]);
}

template <bool Pairwise>
double plain_total(const State& s) {
  double total = 0.0;
  for (Index i = 0; i < s.p.size(); ++i)
    for (Index j = 0; j < s.p.size(); ++j) total += pair_weight<Pairwise>(s, i, j);
  return total;
}

template <bool Pairwise>
void expect_law(GapRates<Pairwise>& rates, const State& s) {
  const Index n = s.p.size();
  const double total = plain_total<Pairwise>(s);
  const double computed = rates.update(s.p);
  ASSERT_NEAR(computed, total, 1e-12 * std::max(1.0, total));
  if (!(total > 0.0)) return;
  const int grid = 200000;
  std::vector<double> hits(static_cast<std::size_t>(n * n), 0.0);
  for (int k = 0; k < grid; ++k) {
    const auto [i, j] = rates.sample((k + 0.5) / grid * computed);
    ASSERT_GT(pair_weight<Pairwise>(s, i, j), 0.0) << i << " -> " << j;
    hits[static_cast<std::size_t>(i * n + j)] += 1.0 / grid;
  }
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      EXPECT_NEAR(hits[static_cast<std::size_t>(i * n + j)], pair_weight<Pairwise>(s, i, j) / total,
                  2.0 * static_cast<double>(n) / grid)
          << i << " -> " << j;
}

class GapRatesSizes : public ::testing::TestWithParam<Index> {};

template <bool Pairwise>
void check_random_states(Index n) {
  Engine engine = stream(7, static_cast<std::uint64_t>(n));
  for (int trial = 0; trial < 4; ++trial) {
    const State s = random_state(engine, n);
    GapRates<Pairwise> rates(0.5, n);
    rates.rebuild(s.c, s.p, s.p);
    expect_law(rates, s);
  }
}

TEST_P(GapRatesSizes, SmithTotalAndPairLawMatchThePlainSums) {
  check_random_states<false>(GetParam());
}
TEST_P(GapRatesSizes, PairwiseTotalAndPairLawMatchThePlainSums) {
  check_random_states<true>(GetParam());
}

// Counts changed one at a time and payoffs moved across each other (the ranks reorder): the
// same total and law as rebuilt from scratch.
template <bool Pairwise>
void check_updates(Index n) {
  Engine engine = stream(8, static_cast<std::uint64_t>(n));
  State s = random_state(engine, n);
  GapRates<Pairwise> rates(0.5, n);
  rates.rebuild(s.c, s.p, s.p);
  for (int step = 0; step < 200; ++step) {
    const Index k = static_cast<Index>(uniform01(engine) * static_cast<double>(n)) % n;
    if (s.c[k] > 0 && uniform01(engine) < 0.5) {
      --s.c[k];
    } else {
      ++s.c[k];
    }
    rates.count_changed(k, s.c[k]);
    const Index m = static_cast<Index>(uniform01(engine) * static_cast<double>(n)) % n;
    s.p[m] += 0.3 * (uniform01(engine) - 0.5);
    GapRates<Pairwise> fresh(0.5, n);
    fresh.rebuild(s.c, s.p, s.p);
    const double expected = fresh.update(s.p);
    ASSERT_NEAR(rates.update(s.p), expected, 1e-12 * std::max(1.0, expected)) << step;
    ASSERT_NEAR(rates.update(s.p), plain_total<Pairwise>(s), 1e-12 * std::max(1.0, expected));
  }
  expect_law(rates, s);
  if constexpr (Pairwise) {
    EXPECT_DOUBLE_EQ(rates.scale(), 0.5 / static_cast<double>(s.c.sum()));
  } else {
    EXPECT_DOUBLE_EQ(rates.scale(), 0.5);
  }
}

TEST_P(GapRatesSizes, SmithUpdatesEqualARebuild) {
  check_updates<false>(GetParam());
}
TEST_P(GapRatesSizes, PairwiseUpdatesEqualARebuild) {
  check_updates<true>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Sizes, GapRatesSizes, ::testing::Values(1, 2, 5, 8, 13, 30));

// Six payoffs of 1.18e18 and a seventh tied with them (where a closed form cancels to 1024):
// every gap is 0, so nobody switches.
TEST(GapRates, HugeTiedPayoffsGiveNoSwitch) {
  State s{CountVector::Constant(7, 10), Vector::Constant(7, 1.18e18)};
  s.p[6] = s.p[0];
  GapRates<false> smith(0.5, 7);
  smith.rebuild(s.c, s.p, s.p);
  EXPECT_EQ(smith.update(s.p), 0.0);
  GapRates<true> pairwise(0.5, 7);
  pairwise.rebuild(s.c, s.p, s.p);
  EXPECT_EQ(pairwise.update(s.p), 0.0);
}

// Nobody in the game: pairwise has no scale and no switch; Smith no switch either.
TEST(GapRates, EmptyGameGivesNoSwitch) {
  const State s{CountVector::Zero(5), Vector::LinSpaced(5, 0.0, 1.0)};
  GapRates<true> pairwise(0.5, 5);
  pairwise.rebuild(s.c, s.p, s.p);
  EXPECT_EQ(pairwise.update(s.p), 0.0);
  EXPECT_EQ(pairwise.scale(), 0.0);
  GapRates<false> smith(0.5, 5);
  smith.rebuild(s.c, s.p, s.p);
  EXPECT_EQ(smith.update(s.p), 0.0);
}

}  // namespace
}  // namespace popsim
