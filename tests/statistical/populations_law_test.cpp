// Agents in several populations.
// 1. Two identical classes of 30 and 70 agents sharing the paper's game have, in aggregate, the
//    law of one population of 100 (each agent's switches depend only on the aggregate payoffs
//    and its own rate; the initial counts add up to the one population's).
// 2. The exact engine and the per-agent reference have the same law in a two-population
//    bimatrix game with different protocols, delays and rates, one population tuned by
//    Algorithm 1.
// Both by two-sample KS tests over 3000 independent replicates, family level 1e-3 (Bonferroni;
// two_sample_ks.hpp). Power: the same tests with one class revising 20% faster fail (checked
// here, so that the comparison cannot pass vacuously).
// 3. Against the mean field, population by population, the mean sup error of x^q falls like
//    N^(-1/2): the least-squares slope over N = 500, 2000, 8000 (24 replicates each) lies within
//    0.15 of -1/2. The slope's sampling error is a few hundredths (means of 24 sups with a
//    spread of about 30%, over a factor 16 in N); 0.15 still excludes a population whose error
//    does not shrink (slope 0) or a biased one (which flattens).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../paper_scenarios.hpp"
#include "../population_problems.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/ensemble/ensemble.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/validate/population_errors.hpp"
#include "two_sample_ks.hpp"

namespace popsim {
namespace {

using Simulate = std::function<SimulationResult(const Problem&, const AgentSpec&, Engine&)>;
// The quantities compared at one output row.
using Quantities = std::function<std::vector<double>(const Trajectory&, Index row)>;

std::vector<std::vector<double>> sample(const Problem& problem, const AgentSpec& agents,
                                        const Simulate& simulate, std::uint64_t seed,
                                        int replicates, const std::vector<Index>& rows,
                                        const Quantities& quantities) {
  std::vector<std::vector<double>> samples;
  for (int r = 0; r < replicates; ++r) {
    Engine rng = stream(seed, static_cast<std::uint64_t>(r));
    const SimulationResult result = simulate(problem, agents, rng);
    std::size_t q = 0;
    for (Index row : rows)
      for (double v : quantities(result.path, row)) {
        if (samples.size() <= q) samples.emplace_back();
        samples[q++].push_back(v);
      }
  }
  return samples;
}

const Simulate kExact = [](const Problem& p, const AgentSpec& a, Engine& e) {
  return simulate_exact(p, a, e);
};
const Simulate kReference = [](const Problem& p, const AgentSpec& a, Engine& e) {
  return simulate_reference(p, a, e);
};

std::string label(const std::vector<Index>& rows, std::size_t per_row, std::size_t q) {
  return "quantity " + std::to_string(q % per_row) + " at row " + std::to_string(rows[q / per_row]);
}

// Aggregate x_1, x_3, y and the rate. The classes' shares are multiples of 1/N, but their sums
// round differently from the one population's shares: rounded to 1e-9, equal values tie in the
// KS statistic as they should.
std::vector<double> aggregate(const Trajectory& path, Index row, int classes) {
  const auto tidy = [](double v) { return std::round(v * 1e9) / 1e9; };
  Vector x = Vector::Zero(3);
  double y = 0.0;
  for (int c = 0; c < classes; ++c) {
    x += path.x(row).segment(3 * c, 3);
    y += path.y(row).segment(3 * c, 3).sum();
  }
  return {tidy(x[0]), tidy(x[2]), tidy(y), path.lambda(row, 0)};
}

constexpr int kReplicates = 3000;

TEST(PopulationsLaw, IdenticalClassesAreOnePopulationInLaw) {
  const Scenario one = testing::paper_fig3(100, 10.0);  // Algorithm 1: lambda moves from t = 4
  const Problem two = testing::split_in_two(one);
  const std::vector<Index> rows = {10, 40, 70, 100};
  const auto a = sample(one, one.agents, kExact, 11, kReplicates, rows,
                        [](const Trajectory& p, Index r) { return aggregate(p, r, 1); });
  const auto b = sample(two, one.agents, kExact, 22, kReplicates, rows,
                        [](const Trajectory& p, Index r) { return aggregate(p, r, 2); });
  const double smallest =
      testing::expect_same_laws(a, b, [&](std::size_t q) { return label(rows, 4, q); });
  ::testing::Test::RecordProperty("smallest_p", std::to_string(smallest));
}

// Drivers revising by Smith under Algorithm 1, a fleet by logit at a fixed rate.
Problem bimatrix(double horizon) {
  return testing::bimatrix(
      testing::block_population("drivers", 0.6, Protocol{Smith{0.4}}, 0.5,
                                testing::values({0.8, 0.2}),
                                Algorithm1Spec{.lambda = 1.0, .delta = 0.25}),
      testing::block_population("fleet", 0.4, Protocol{Logit{0.5}}, 2.0,
                                testing::values({0.5, 0.5}), FixedRateSpec{0.5}),
      horizon);
}

// x of each population's first strategy, everything in transit, the drivers' rate.
std::vector<double> bimatrix_quantities(const Trajectory& path, Index row) {
  return {path.x(row)[0], path.x(row)[2], path.y(row).sum(), path.lambda(row, 0)};
}

AgentSpec agents(Count N) {
  AgentSpec spec;
  spec.N = N;
  spec.control_step = 0.01;
  return spec;
}

TEST(PopulationsLaw, ExactEngineAndReferenceAgreeInLawForTwoPopulations) {
  const Problem problem = bimatrix(8.0);
  const std::vector<Index> rows = {5, 20, 50, 80};
  const auto a = sample(problem, agents(60), kExact, 33, kReplicates, rows, bimatrix_quantities);
  const auto b =
      sample(problem, agents(60), kReference, 44, kReplicates, rows, bimatrix_quantities);
  const double smallest =
      testing::expect_same_laws(a, b, [&](std::size_t q) { return label(rows, 4, q); });
  ::testing::Test::RecordProperty("smallest_p", std::to_string(smallest));
}

TEST(PopulationsLaw, TheComparisonSeesAFasterClass) {
  Problem problem = bimatrix(8.0);
  Problem faster = problem;
  faster.populations[1].rate = FixedRateSpec{0.6};
  const std::vector<Index> rows = {20, 50, 80};
  const auto a = sample(problem, agents(60), kExact, 55, kReplicates, rows, bimatrix_quantities);
  const auto b = sample(faster, agents(60), kReference, 66, kReplicates, rows, bimatrix_quantities);
  double smallest = 1.0;
  for (std::size_t q = 0; q < a.size(); ++q)
    if (a[q] != b[q])
      smallest = std::min(smallest, testing::ks_p_value(testing::ks_statistic(a[q], b[q]),
                                                        a[q].size(), b[q].size()));
  EXPECT_LT(smallest, 1e-3 / static_cast<double>(a.size()));
}

TEST(PopulationsLaw, EachPopulationFollowsTheMeanFieldAtRateOneOverRootN) {
  const Problem problem = bimatrix(10.0);
  const MeanfieldResult meanfield = solve_meanfield(problem, MeanfieldSpec{});
  const std::vector<Count> sizes = {500, 2000, 8000};
  std::vector<std::vector<PopulationError>> errors;
  for (Count N : sizes) {
    const ReplicateStore store = run_ensemble(24, 2, 7, [&](Engine& engine, int) {
      return simulate_exact(problem, agents(N), engine).path;
    });
    errors.push_back(population_errors(store, meanfield.path, problem.layout()));
  }
  for (int q = 0; q < 2; ++q) {
    const double slope = population_slope(sizes, errors, q);
    ::testing::Test::RecordProperty("slope_" + std::to_string(q), std::to_string(slope));
    EXPECT_NEAR(slope, -0.5, 0.15) << "population " << q;
    EXPECT_GT(errors[0][static_cast<std::size_t>(q)].sup_error_mean,
              errors[2][static_cast<std::size_t>(q)].sup_error_mean);
  }
}

}  // namespace
}  // namespace popsim
