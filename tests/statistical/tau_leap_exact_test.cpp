// Tau-leaping against the exact simulator at N = 10^5 (fig1, t <= 10): ensemble means of x_1,
// x_3 and y at t = 2, 5 and 10 agree within their confidence intervals, for midpoint leaping
// at tau = 0.01 and the first-order scheme at tau = 0.001. Each method runs 48 independent
// replicates (different seeds); a difference of means is compared with 4 standard errors of
// the difference (sqrt(s_a^2 / R + s_b^2 / R)): 18 comparisons at 4 sigma have a false-alarm
// chance of about 1e-3 in all. The per-replicate sd is a few 1e-3 (the N^(-1/2) noise grown
// along the oscillation), so 4 standard errors are ~2e-3 or more; the biases (midpoint ~1e-5 at
// tau = 0.01, first order ~0.47 tau = 5e-4: tau_leap_meanfield_test.cpp) are below that, while
// a wrong rate, delay or split moves the means by 1e-2 or more within a period.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/scenario/run.hpp"

namespace popsim {
namespace {

constexpr int kReplicates = 48;

// simulate_agents: the method the scenario names.
std::function<SimulationResult(const Scenario&, Engine&)> simulate_agents_fn() {
  return [](const Scenario& s, Engine& e) { return simulate_agents(s, e); };
}

struct Moments {
  double mean = 0.0;
  double variance = 0.0;  // sample variance
};

// For each (row, quantity): the sample moments over the replicates.
using Simulate = std::function<SimulationResult(const Scenario&, Engine&)>;

std::vector<Moments> moments(const Scenario& s, const Simulate& simulate, std::uint64_t seed,
                             const std::vector<Index>& rows) {
  std::vector<std::vector<double>> samples(3 * rows.size());
  for (int r = 0; r < kReplicates; ++r) {
    Engine rng = stream(seed, static_cast<std::uint64_t>(r));
    const SimulationResult result = simulate(s, rng);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      samples[3 * k + 0].push_back(result.path.x(rows[k])[0]);
      samples[3 * k + 1].push_back(result.path.x(rows[k])[2]);
      samples[3 * k + 2].push_back(result.path.y(rows[k]).sum());
    }
  }
  std::vector<Moments> out;
  for (const std::vector<double>& v : samples) {
    Moments m;
    for (double x : v) m.mean += x / kReplicates;
    for (double x : v) m.variance += (x - m.mean) * (x - m.mean) / (kReplicates - 1);
    out.push_back(m);
  }
  return out;
}

void expect_same_means(const Scenario& leap, const Simulate& simulate, std::uint64_t seed) {
  Scenario exact = leap;
  exact.agents.method = AgentMethod::kExact;
  const std::vector<Index> rows = {20, 50, 100};  // t = 2, 5, 10
  const std::vector<Moments> a = moments(exact, simulate_agents_fn(), 101, rows);
  const std::vector<Moments> b = moments(leap, simulate, seed, rows);
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double se = std::sqrt((a[k].variance + b[k].variance) / kReplicates);
    EXPECT_LT(std::abs(a[k].mean - b[k].mean), 4.0 * se)
        << "row " << rows[k / 3] << " quantity " << k % 3 << ": exact " << a[k].mean
        << ", tau-leap " << b[k].mean;
    // The spreads agree too (a leap that drew too few departures would be too calm): the ratio
    // of sample variances of 48 draws each is within [1/3, 3] with probability > 0.999.
    EXPECT_LT(b[k].variance, 3.0 * a[k].variance) << k;
    EXPECT_GT(b[k].variance, a[k].variance / 3.0) << k;
  }
}

Scenario fig1_leap(double tau) {
  Scenario s = testing::paper_fig1(100000, 10.0);
  s.agents.method = AgentMethod::kTauLeap;
  s.agents.tau = tau;
  return s;
}

TEST(TauLeapExact, MidpointMeansAgreeWithTheExactMethodAtTenToTheFive) {
  expect_same_means(fig1_leap(0.01), simulate_agents_fn(), 202);
}

TEST(TauLeapExact, FirstOrderMeansAgreeWithTheExactMethodAtTenToTheFive) {
  expect_same_means(
      fig1_leap(0.001),
      [](const Scenario& s, Engine& e) {
        AgentSpec first_order = s.agents;
        first_order.scheme = TauLeapScheme::kFirstOrder;
        return simulate_tau_leap(s, first_order, e);
      },
      303);
}

}  // namespace
}  // namespace popsim
