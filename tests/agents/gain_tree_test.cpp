// GainTree (the incremental Smith / pairwise rates) against the plain sums: its total is
// sum_{i,j} c_i w_j [p_j - p_i]_+, the pairs it draws have exactly the probabilities
// c_i w_j [p_j - p_i]_+ / total (checked by sweeping u over [0, total): each pair owns at most
// three intervals of u, so a grid of K points measures its probability to 6 / K), and updates
// in place give what a rebuild gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "popsim/agents/detail/gain_tree.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"

namespace popsim {
namespace {

struct State {
  std::vector<double> c, w, p;
};

// Random counts (some zero), weights and payoffs with exact ties.
State random_state(Engine& engine, Index n) {
  State s;
  for (Index k = 0; k < n; ++k) {
    s.c.push_back(uniform01(engine) < 0.2 ? 0.0 : std::floor(50.0 * uniform01(engine)));
    s.w.push_back(uniform01(engine) < 0.1 ? 0.0 : uniform01(engine));
    s.p.push_back(uniform01(engine) < 0.2 && k > 0 ? s.p[static_cast<std::size_t>(k) / 2]
                                                   : 2.0 * uniform01(engine) - 1.0);
  }
  return s;
}

double pair_weight(const State& s, std::size_t i, std::size_t j) {
  return s.c[i] * s.w[j] * std::max(0.0, s.p[j] - s.p[i]);
}

double plain_total(const State& s) {
  double total = 0.0;
  for (std::size_t i = 0; i < s.c.size(); ++i)
    for (std::size_t j = 0; j < s.c.size(); ++j) total += pair_weight(s, i, j);
  return total;
}

void expect_law(const GainTree& tree, const State& s) {
  const std::size_t n = s.c.size();
  const double total = plain_total(s);
  ASSERT_NEAR(tree.total(), total, 1e-12 * std::max(1.0, total));
  if (!(total > 0.0)) return;
  const int grid = 100000;
  std::vector<double> hits(n * n, 0.0);
  for (int k = 0; k < grid; ++k) {
    const auto [i, j] = tree.sample((k + 0.5) / grid * tree.total());
    ASSERT_GT(pair_weight(s, static_cast<std::size_t>(i), static_cast<std::size_t>(j)), 0.0)
        << i << " -> " << j;
    hits[static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j)] += 1.0 / grid;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      EXPECT_NEAR(hits[i * n + j], pair_weight(s, i, j) / total, 6.0 / grid) << i << " -> " << j;
}

class GainTreeSizes : public ::testing::TestWithParam<Index> {};

TEST_P(GainTreeSizes, TotalAndPairLawMatchThePlainSums) {
  Engine engine = stream(5, static_cast<std::uint64_t>(GetParam()));
  for (int trial = 0; trial < 5; ++trial) {
    const State s = random_state(engine, GetParam());
    GainTree tree(GetParam());
    tree.rebuild(s.c, s.w, s.p);
    expect_law(tree, s);
  }
}

TEST_P(GainTreeSizes, UpdatesInPlaceEqualARebuild) {
  const Index n = GetParam();
  Engine engine = stream(6, static_cast<std::uint64_t>(n));
  State s = random_state(engine, n);
  GainTree tree(n);
  tree.rebuild(s.c, s.w, s.p);
  for (int step = 0; step < 300; ++step) {
    // Small payoff moves (neighbours swap now and then), a count and a weight per step.
    for (int m = 0; m < 3; ++m) {
      const auto i = static_cast<std::size_t>(uniform01(engine) * static_cast<double>(n));
      s.p[i] += step % 50 == 0 ? 2.0 * uniform01(engine) - 1.0 : 0.05 * (uniform01(engine) - 0.5);
      tree.set_payoff(static_cast<Index>(i), s.p[i]);
    }
    const auto k = static_cast<std::size_t>(uniform01(engine) * static_cast<double>(n));
    s.c[k] = std::max(0.0, s.c[k] + (uniform01(engine) < 0.5 ? -1.0 : 1.0));
    tree.set_count(static_cast<Index>(k), s.c[k]);
    s.w[k] = uniform01(engine);
    tree.set_weight(static_cast<Index>(k), s.w[k]);
    tree.commit();
    ASSERT_NEAR(tree.total(), plain_total(s), 1e-12 * std::max(1.0, plain_total(s)));
  }
  expect_law(tree, s);
}

INSTANTIATE_TEST_SUITE_P(Sizes, GainTreeSizes, ::testing::Values(1, 2, 3, 7, 12, 33));

TEST(GainTree, NoCancellationAmongHugeTiedPayoffs) {
  // Six payoffs of 1.18e18 and a seventh tied with them: nobody gains, the total is exactly 0
  // (the closed form sum_above w_j p_j - W p_i leaves 1024 here).
  const State s{{1, 1, 1, 1, 1, 1, 1},
                {1, 1, 1, 1, 1, 1, 1},
                {1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18, 1.18e18}};
  GainTree tree(7);
  tree.rebuild(s.c, s.w, s.p);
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
  GainTree tree(10);
  const std::vector<double> zero(10, 0.0), one(10, 1.0);
  std::vector<double> p(10);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<double>(k);
  tree.rebuild(zero, one, p);
  EXPECT_EQ(tree.total(), 0.0);
  tree.rebuild(one, one, std::vector<double>(10, 0.25));
  EXPECT_EQ(tree.total(), 0.0);
}

}  // namespace
}  // namespace popsim
