// GainTree (the incremental Smith / pairwise rates) against the plain sums: its total is
// sum_{i,j} c_i w_j [p_j - p_i]_+ (w_j = 1 for Smith, c_j for pairwise), the pairs it draws
// have exactly the probabilities c_i w_j [p_j - p_i]_+ / total, and updates in place (counts,
// payoffs that change rank, any number of leaves per commit) give what the plain sums give.
// The law is checked by sweeping u over [0, total) on a grid of K points: the draw splits u by
// whole agent (or destination) numbers, so the u that give a pair (i, j) form at most
// 3 (c_i + 1) (c_j + 1) intervals, each measured to 1 / K; small counts keep that bound tight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "popsim/agents/detail/gain_tree.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"

namespace popsim {
namespace {

constexpr double kMostCount = 3.0;  // counts 0..3 in the law tests

struct State {
  std::vector<double> c, p;
};

// Random counts (some zero) up to `most` and payoffs with exact ties.
State random_state(Engine& engine, Index n, double most = kMostCount) {
  State s;
  for (Index k = 0; k < n; ++k) {
    s.c.push_back(uniform01(engine) < 0.2 ? 0.0 : std::floor((most + 1.0) * uniform01(engine)));
    s.p.push_back(uniform01(engine) < 0.2 && k > 0 ? s.p[static_cast<std::size_t>(k) / 2]
                                                   : 2.0 * uniform01(engine) - 1.0);
  }
  return s;
}

template <bool CountWeights>
double pair_weight(const State& s, std::size_t i, std::size_t j) {
  const double w = CountWeights ? s.c[j] : 1.0;
  return s.c[i] * w * std::max(0.0, s.p[j] - s.p[i]);
}

template <bool CountWeights>
double plain_total(const State& s) {
  double total = 0.0;
  for (std::size_t i = 0; i < s.c.size(); ++i)
    for (std::size_t j = 0; j < s.c.size(); ++j) total += pair_weight<CountWeights>(s, i, j);
  return total;
}

template <bool CountWeights>
void expect_law(const GainTree<CountWeights>& tree, const State& s) {
  const std::size_t n = s.c.size();
  const double total = plain_total<CountWeights>(s);
  ASSERT_NEAR(tree.total(), total, 1e-12 * std::max(1.0, total));
  if (!(total > 0.0)) return;
  const int grid = 400000;
  std::vector<double> hits(n * n, 0.0);
  for (int k = 0; k < grid; ++k) {
    const auto [i, j] = tree.sample((k + 0.5) / grid * tree.total());
    ASSERT_GT(
        pair_weight<CountWeights>(s, static_cast<std::size_t>(i), static_cast<std::size_t>(j)), 0.0)
        << i << " -> " << j;
    hits[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)] += 1.0 / grid;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double intervals = 3.0 * (s.c[i] + 1.0) * (s.c[j] + 1.0);
      EXPECT_NEAR(hits[i * n + j], pair_weight<CountWeights>(s, i, j) / total, intervals / grid)
          << i << " -> " << j;
    }
}

template <bool CountWeights>
void expect_law_of_random_states(Index n) {
  Engine engine = stream(5, static_cast<std::uint64_t>(n));
  for (int trial = 0; trial < 4; ++trial) {
    const State s = random_state(engine, n);
    GainTree<CountWeights> tree(n);
    tree.rebuild(s.c, s.p);
    expect_law(tree, s);
  }
}

// Per step 1 to 8 payoffs move (mostly a little, sometimes across many ranks) and a count
// changes: every way of committing (paths side by side for up to 4 leaves, level by level, all
// nodes past the list's capacity) against the plain sums.
template <bool CountWeights>
void expect_updates_equal_the_plain_sums(Index n) {
  Engine engine = stream(6, static_cast<std::uint64_t>(n));
  State s = random_state(engine, n);
  GainTree<CountWeights> tree(n);
  tree.rebuild(s.c, s.p);
  const auto any = [&] {
    return static_cast<std::size_t>(uniform01(engine) * static_cast<double>(n));
  };
  for (int step = 0; step < 400; ++step) {
    const int moves = 1 + step % 8;
    for (int m = 0; m < moves; ++m) {
      const std::size_t i = any();
      s.p[i] += step % 50 == 0 ? 2.0 * uniform01(engine) - 1.0 : 0.05 * (uniform01(engine) - 0.5);
      tree.set_payoff(static_cast<Index>(i), s.p[i]);
    }
    const std::size_t k = any();
    s.c[k] = std::clamp(s.c[k] + (uniform01(engine) < 0.5 ? -1.0 : 1.0), 0.0, kMostCount);
    tree.set_count(static_cast<Index>(k), s.c[k]);
    tree.commit();
    ASSERT_NEAR(tree.total(), plain_total<CountWeights>(s),
                1e-12 * std::max(1.0, plain_total<CountWeights>(s)))
        << "step " << step;
  }
  expect_law(tree, s);
}

class GainTreeSizes : public ::testing::TestWithParam<Index> {};

TEST_P(GainTreeSizes, SmithTotalAndPairLawMatchThePlainSums) {
  expect_law_of_random_states<false>(GetParam());
}
TEST_P(GainTreeSizes, PairwiseTotalAndPairLawMatchThePlainSums) {
  expect_law_of_random_states<true>(GetParam());
}
TEST_P(GainTreeSizes, SmithUpdatesInPlaceEqualThePlainSums) {
  expect_updates_equal_the_plain_sums<false>(GetParam());
}
TEST_P(GainTreeSizes, PairwiseUpdatesInPlaceEqualThePlainSums) {
  expect_updates_equal_the_plain_sums<true>(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Sizes, GainTreeSizes, ::testing::Values(1, 2, 3, 7, 12, 33));

// Large counts (agent numbers up to 10^6 in doubles): the total and that every pair drawn
// has a positive rate, over a coarse grid.
TEST(GainTree, LargeCountsDrawOnlyPairsWithARate) {
  Engine engine = stream(7, 0);
  for (Index n : {5, 48, 100}) {
    const State s = random_state(engine, n, 1e6);
    GainTree<true> pairwise(n);
    GainTree<false> smith(n);
    pairwise.rebuild(s.c, s.p);
    smith.rebuild(s.c, s.p);
    ASSERT_NEAR(pairwise.total(), plain_total<true>(s), 1e-12 * plain_total<true>(s));
    ASSERT_NEAR(smith.total(), plain_total<false>(s), 1e-12 * plain_total<false>(s));
    for (int k = 0; k <= 20000; ++k) {
      const double u = std::min(k / 20000.0, std::nextafter(1.0, 0.0));
      const auto [i, j] = pairwise.sample(u * pairwise.total());
      ASSERT_GT(pair_weight<true>(s, static_cast<std::size_t>(i), static_cast<std::size_t>(j)),
                0.0);
      const auto [a, b] = smith.sample(u * smith.total());
      ASSERT_GT(pair_weight<false>(s, static_cast<std::size_t>(a), static_cast<std::size_t>(b)),
                0.0);
    }
  }
}

TEST(GainTree, NoCancellationAmongHugeTiedPayoffs) {
  // Six payoffs of 1.18e18 and a seventh tied with them: nobody gains, the total is exactly 0
  // (the closed form sum_above w_j p_j - W p_i leaves 1024 here).
  const State s{{1, 1, 1, 1, 1, 1, 1},
                {1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18}};
  GainTree<false> tree(7);
  tree.rebuild(s.c, s.p);
  EXPECT_EQ(tree.total(), 0.0);
  // One strategy a hair lower: only it gains, by the gap to each of the six.
  State t = s;
  t.p[3] = std::nextafter(1.18e18, 0.0);
  tree.set_payoff(3, t.p[3]);
  tree.commit();
  EXPECT_EQ(tree.total(), 6.0 * (1.18e18 - t.p[3]));
  expect_law(tree, t);
}

TEST(GainTree, EveryCountZeroOrEveryPayoffEqualHasNoRate) {
  const std::vector<double> zero(10, 0.0), one(10, 1.0);
  std::vector<double> p(10);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<double>(k);
  GainTree<false> smith(10);
  smith.rebuild(zero, p);
  EXPECT_EQ(smith.total(), 0.0);
  smith.rebuild(one, std::vector<double>(10, 0.25));
  EXPECT_EQ(smith.total(), 0.0);
  GainTree<true> pairwise(10);
  pairwise.rebuild(zero, p);
  EXPECT_EQ(pairwise.total(), 0.0);
  EXPECT_EQ(pairwise.total_weight(), 0.0);
}

}  // namespace
}  // namespace popsim
