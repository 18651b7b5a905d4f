// Zero delays, fixed lambda: in a short window [0, h] the number of i -> j switches of the exact
// simulator is Poisson with mean lambda c_i rho_ij(p(x0)) h, up to the drift of the rates inside
// the window (relative 5e-4 here, far below the tolerance). Checked over many replicates:
// the total count, its dispersion, and the split over the pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/agents/detail/exact_engine_view.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {
namespace {

TEST(AgentsCtmcRate, SwitchesInAShortWindowMatchTheExactRate) {
  Scenario s = testing::paper_fig1(100000);
  s.populations[0].delays = Delays::none(3);
  const double lambda = 1.0, window = 1e-3;
  const int replicates = 1000;
  const CountVector initial = initial_counts(s.populations[0].x0, s.agents.N);
  const Vector p0 = s.game.payoff(s.populations[0].x0);
  const Matrix rho = s.populations[0].protocol.switch_probabilities(s.populations[0].x0, p0);

  Matrix counted = Matrix::Zero(3, 3);
  std::vector<double> per_replicate;
  for (int r = 0; r < replicates; ++r) {
    Engine rng = stream(20240, static_cast<std::uint64_t>(r));
    int switches = 0;
    visit_exact_engine(s, initial, lambda, rng, [&](ExactEngineView& sim) {
      while (sim.advance(window) == AgentEvent::kSwitch) {
        counted(sim.last_from(), sim.last_to()) += 1.0;
        ++switches;
      }
    });
    per_replicate.push_back(switches);
  }

  Matrix expected(3, 3);  // per window, summed over replicates
  for (Index i = 0; i < 3; ++i)
    for (Index j = 0; j < 3; ++j)
      expected(i, j) = replicates * lambda * static_cast<double>(initial[i]) * rho(i, j) * window;
  const double total_expected = expected.sum();  // 22 250 for the paper's x0
  const double total = counted.sum();
  // Poisson total: 5 standard deviations (two-sided chance 6e-7 for a correct simulator).
  EXPECT_NEAR(total, total_expected, 5.0 * std::sqrt(total_expected));

  // Dispersion: sample variance / mean of a Poisson count is 1 +- sqrt(2 / (R - 1)); 5 sigma.
  const double mean = total / replicates;
  double squares = 0.0;
  for (double k : per_replicate) squares += (k - mean) * (k - mean);
  const double dispersion = squares / (replicates - 1) / mean;
  EXPECT_NEAR(dispersion, 1.0, 5.0 * std::sqrt(2.0 / (replicates - 1)));

  // Split over the pairs: chi-square against the multinomial with the expected shares, over
  // the pairs with positive rate (1->2, 1->3, 3->2: 2 degrees of freedom). 27.6 is the
  // 1 - 1e-6 quantile of chi-square(2).
  double chi2 = 0.0;
  int cells = 0;
  for (Index i = 0; i < 3; ++i) {
    for (Index j = 0; j < 3; ++j) {
      if (expected(i, j) == 0.0) {
        EXPECT_EQ(counted(i, j), 0.0) << i << " -> " << j << " has rate 0";
        continue;
      }
      const double e = expected(i, j) * total / total_expected;
      chi2 += (counted(i, j) - e) * (counted(i, j) - e) / e;
      ++cells;
    }
  }
  EXPECT_EQ(cells, 3);
  EXPECT_LT(chi2, 27.6);
}

}  // namespace
}  // namespace popsim
