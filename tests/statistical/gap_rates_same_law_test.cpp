// The exact simulator on games of 16 to 47 strategies, where it takes the rates in payoff order
// (GapRates: Smith and pairwise on linear and congestion games), has the law of the per-agent
// reference: two-sample Kolmogorov-Smirnov tests of three shares and the mass in transit at
// three times over 3000 independent replicates of each, at family level 1e-3 per scenario
// (Bonferroni; ties in the discrete shares make the test conservative), as
// agents_same_law_test.cpp does for the other paths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "../under_sanitizer.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/simulate.hpp"
#include "two_sample_ks.hpp"

namespace popsim {
namespace {

// x_0, x_mid, x_last and y at each row, one sample per replicate.
std::vector<std::vector<double>> sample(const Scenario& s, bool exact, std::uint64_t seed,
                                        const std::vector<Index>& rows) {
  const Index n = s.game.size();
  std::vector<std::vector<double>> samples(4 * rows.size());
  for (int r = 0; r < 3000; ++r) {
    Engine rng = stream(seed, static_cast<std::uint64_t>(r));
    const SimulationResult result =
        exact ? simulate_exact(s, s.agents, rng) : simulate_reference(s, s.agents, rng);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Vector x = result.path.x(rows[k]);
      samples[4 * k + 0].push_back(x[0]);
      samples[4 * k + 1].push_back(x[n / 2]);
      samples[4 * k + 2].push_back(x[n - 1]);
      samples[4 * k + 3].push_back(result.path.y(rows[k]).sum());
    }
  }
  return samples;
}

void expect_same_law(const Scenario& s) {
  ASSERT_GE(s.game.size(), exact_detail::kGapRatesMinimum);
  ASSERT_LT(s.game.size(), exact_detail::kGainTreeMinimum);
  const std::vector<Index> rows = {20, 80, 200};
  const auto a = sample(s, true, 3003, rows);
  const auto b = sample(s, false, 4004, rows);
  const char* names[] = {"x_0", "x_mid", "x_last", "y"};
  const double smallest = testing::expect_same_laws(a, b, [&](std::size_t q) {
    return s.name + ": " + names[q % 4] +
           " at t = " + std::to_string(static_cast<double>(rows[q / 4]) / 10.0);
  });
  ::testing::Test::RecordProperty("smallest_p_" + s.name, std::to_string(smallest));
}

// A dense n-strategy linear game (every payoff moves at every count change), N = 60, delays
// growing with |i - j|, one pair that joins at once, an uneven start.
Scenario dense(const std::string& name, Index n, Protocol protocol) {
  Matrix A(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j)
      A(i, j) = std::sin(1.3 * static_cast<double>(i) + 0.7 * static_cast<double>(j * j));
  const Vector index = Vector::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  Scenario s = testing::paper_fig1(60, 20.0);
  s.name = name;
  s.game = Game::matrix(A, Vector::Zero(n));
  s.populations[0].protocol = std::move(protocol);
  s.populations[0].delays = Delays::abs_diff(n, 0.2);
  s.populations[0].delays.d(2, 7) = 0.0;  // 3 -> 8 joins at once
  s.populations[0].x0 = (1.2 + index.array().cos()).matrix();
  s.populations[0].x0 /= s.populations[0].x0.sum();
  return s;
}

// rho below the admissible bounds' order (row sums of gains up to about 2 n for Smith, 2 for
// pairwise).
TEST(GapRatesSameLaw, SmithOnADense16StrategyGame) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 16 strategies: slow under ASan (GapRates' memory use is "
                  "covered there by gap_rates_test)";
#endif
  expect_same_law(dense("smith-dense-16", 16, Protocol{Smith{0.03}}));
}

TEST(GapRatesSameLaw, PairwiseOnADense16StrategyGame) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 16 strategies: slow under ASan (GapRates' memory use is "
                  "covered there by gap_rates_test)";
#endif
  expect_same_law(dense("pairwise-dense-16", 16, Protocol{Pairwise{0.3}}));
}

TEST(GapRatesSameLaw, SmithOnA20TaskCongestionGame) {
#ifdef POPSIM_UNDER_ASAN
  GTEST_SKIP() << "3000 replicates of 20 strategies: slow under ASan (GapRates' memory use is "
                  "covered there by gap_rates_test)";
#endif
  // Linear costs, every task at a different base cost and slope, an uneven start on all of
  // them.
  const Index n = 20;
  Scenario s = testing::paper_fig1(60, 20.0);
  s.name = "congestion-20";
  const Vector index = Vector::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  s.game = Game::congestion(0.05 * index.array().sin().abs(), 1.0 + 0.1 * index.array(), 1.0);
  s.populations[0].protocol = Protocol{Smith{0.02}};
  s.populations[0].delays = Delays::abs_diff(n, 0.1);
  s.populations[0].x0 = (1.2 + index.array().cos()).matrix();
  s.populations[0].x0 /= s.populations[0].x0.sum();
  expect_same_law(s);
}

}  // namespace
}  // namespace popsim
