// Several populations in the model: their layout on the flat state, the flat game, delays and
// initial state the engines see, and the structural checks with their key paths.
#include <gtest/gtest.h>

#include <string>

#include "../population_problems.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {
namespace {

const auto vec = testing::values;

// Two populations of 2 strategies each in a 4 x 4 block game.
Problem bimatrix() {
  return testing::bimatrix(
      testing::block_population("drivers", 0.6, Protocol{Smith{}}, 0.5, vec({0.8, 0.2}), {}),
      testing::block_population("fleet", 0.4, Protocol{Smith{}}, 2.0, vec({0.5, 0.5}), {}), 30.0);
}

// The paper's RPS shared by a fast and a slow class (strategies 0: the game's three).
Problem classes() {
  Problem problem;
  problem.coupling = Coupling::kShared;
  problem.populations = {Population{}, Population{}};
  problem.populations[0].name = "fast";
  problem.populations[0].mass = 0.3;
  problem.populations[0].x0 = vec({0.6, 0.3, 0.1});
  problem.populations[1].name = "slow";
  problem.populations[1].mass = 0.7;
  problem.populations[1].x0 = vec({0.2, 0.2, 0.6});
  return problem;
}

std::string first_key(const Problem& problem) {
  Violations v;
  check_problem_structure(problem, v);
  return v.empty() ? std::string() : v.front().key + ": " + v.front().message;
}

TEST(Layout, BlocksAreConsecutiveInPopulationOrder) {
  const Layout layout({2, 3, 1});
  EXPECT_EQ(layout.populations(), 3);
  EXPECT_EQ(layout.strategies(), 6);
  EXPECT_EQ(layout.block(1).offset, 2);
  EXPECT_EQ(layout.block(1).size, 3);
  EXPECT_EQ(layout.block(2).offset, 5);
  EXPECT_EQ(layout.population_of(0), 0);
  EXPECT_EQ(layout.population_of(4), 1);
  EXPECT_EQ(layout.population_of(5), 2);
}

TEST(Populations, BlockGameKeepsTheGameAndStacksTheShares) {
  const Problem problem = bimatrix();
  EXPECT_EQ(problem.strategies(), 4);
  EXPECT_EQ(first_key(problem), "");
  const Vector x = flat_initial_state(problem);
  EXPECT_EQ(x, vec({0.48, 0.12, 0.2, 0.2}));
  // Population 2's payoffs are its block of A x.
  const Vector p = flat_game(problem).payoff(x);
  EXPECT_DOUBLE_EQ(p[2], -0.48 + 0.12);
}

TEST(Populations, FlatDelaysAreBlockDiagonalAndForbidCrossMoves) {
  const Delays d = flat_delays(bimatrix());
  ASSERT_EQ(d.d.rows(), 4);
  EXPECT_EQ(d.d(0, 1), 0.5);
  EXPECT_EQ(d.d(2, 3), 2.0);
  EXPECT_TRUE(d.allowed(0, 1));
  EXPECT_TRUE(d.allowed(3, 2));
  for (Index j = 0; j < 2; ++j)
    for (Index i = 2; i < 4; ++i) {
      EXPECT_FALSE(d.allowed(j, i)) << j << " -> " << i;
      EXPECT_FALSE(d.allowed(i, j)) << i << " -> " << j;
    }
}

TEST(Populations, ASharedGamePaysEveryClassTheAggregatePayoff) {
  const Problem problem = classes();
  EXPECT_EQ(problem.strategies(), 6);
  EXPECT_EQ(first_key(problem), "");
  const Vector x = flat_initial_state(problem);
  const Vector aggregate = x.head(3) + x.tail(3);
  const Vector expected = problem.game.payoff(aggregate);
  const Vector p = flat_game(problem).payoff(x);
  for (Index i = 0; i < 3; ++i) {
    EXPECT_NEAR(p[i], expected[i], 1e-15);
    EXPECT_NEAR(p[3 + i], expected[i], 1e-15);
  }
}

TEST(Populations, ASharedCongestionGameSharesItsResources) {
  Problem problem = classes();
  problem.game = Game::congestion(vec({0.0, 0.2, 0.1}), vec({2.0, 1.5, 3.0}), 1.0);
  const Vector x = flat_initial_state(problem);
  const Vector expected = problem.game.payoff(x.head(3) + x.tail(3));
  const Vector p = flat_game(problem).payoff(x);
  for (Index i = 0; i < 3; ++i) EXPECT_NEAR(p[3 + i], expected[i], 1e-15);
}

TEST(Populations, OnePopulationKeepsItsKeysUnprefixed) {
  Problem problem;
  EXPECT_EQ(population_prefix(problem, 0), "");
  problem.populations[0].name = "all";
  EXPECT_EQ(population_prefix(problem, 0), "population[1].");
  EXPECT_EQ(population_prefix(bimatrix(), 1), "population[2].");
}

TEST(PopulationChecks, MassesMustSumToOne) {
  Problem problem = bimatrix();
  problem.populations[1].mass = 0.5;
  EXPECT_EQ(first_key(problem),
            "population[1].mass: the populations' masses must sum to 1, they sum to 1.1");
}

TEST(PopulationChecks, BlocksMustCoverTheGame) {
  Problem problem = bimatrix();
  problem.populations[1].strategies = 3;
  EXPECT_EQ(first_key(problem),
            "population[1].strategies: the populations have 5 strategies in all; the game has 4 "
            "(one block of strategies per population)");
}

TEST(PopulationChecks, APopulationNeedsAStrategy) {
  Problem problem = bimatrix();
  problem.populations[1].strategies = -1;
  EXPECT_EQ(first_key(problem),
            "population[2].strategies: a population needs at least one strategy, got -1");
}

TEST(PopulationChecks, SharedGameNeedsItsStrategiesInEveryClass) {
  Problem problem = classes();
  problem.populations[1].strategies = 2;
  EXPECT_EQ(first_key(problem),
            "population[2].strategies: populations sharing the game need its 3 strategies, got 2");
}

TEST(PopulationChecks, EachPopulationIsCheckedUnderItsOwnKeys) {
  Problem problem = bimatrix();
  problem.populations[1].x0 = vec({0.5, 0.6});
  problem.populations[0].delays.d(0, 1) = -1.0;
  Violations v;
  check_problem_structure(problem, v);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].key, "population[1].delays.d[0][1]");
  EXPECT_EQ(v[1].key, "population[2].initial.x");
}

}  // namespace
}  // namespace popsim
