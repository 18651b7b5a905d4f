// A problem: everything that defines the model's solution, whichever engine computes it. The
// game, the populations (each with its revision protocol, transit delays, initial state and rate
// policy), and the output grid. Engines (meanfield/, agents/) take a Problem plus their own
// numerical settings; a scenario (scenario/) is a Problem plus names, engine settings and where
// each value came from. Build one in code, check it with check_problem (analysis/), run it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "popsim/core/error.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/population.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

// Outputs at t = k * output_step, k = 0, 1, ... while k * output_step <= horizon.
struct TimeSpec {
  double horizon = 30.0;
  double output_step = 0.1;
};

// How the game's payoffs couple the populations.
enum class Coupling {
  // The game is over all populations' strategies, block after block (a multi-population
  // game: a block payoff matrix, a congestion game with shared tasks); population p's payoffs
  // are its block of F(x).
  kBlocks,
  // Every population has the game's n strategies and earns F(x^1 + ... + x^P): classes of
  // agents sharing one game (fast and slow revisers of the same tasks).
  kShared,
};

struct Problem {
  Game game = Game::rps(1.0, 2.0);
  Coupling coupling = Coupling::kBlocks;
  std::vector<Population> populations = {Population{}};
  // When set, this one policy sets a rate lambda(t) shared by every population, population p
  // revising at kappa_p lambda(t); otherwise each population follows its own rate spec.
  std::optional<RateSpec> shared_rate;
  TimeSpec time;

  // Strategies of all populations together (the engines' flat state).
  Index strategies() const;
  int population_count() const { return static_cast<int>(populations.size()); }
  // Population q's strategies: as given, or the game's when it gives 0.
  Index size_of(int population) const;
  Layout layout() const;
};

// The payoff map on the flat state of all populations: the game itself for kBlocks; for
// kShared, F applied to the aggregate (a linear game's matrix tiled P x P, a congestion game's
// tasks shared through its resources).
Game flat_game(const Problem& problem);

// The delays on the flat state: each population's matrix on the diagonal, every move from one
// population's strategy to another's forbidden.
Delays flat_delays(const Problem& problem);

// The flat in-game state at t = 0: m_p times population p's initial shares, block by block.
Vector flat_initial_state(const Problem& problem);

// The flat transit at t = 0: m_p times population p's initial.y, block by block (zeros when
// nobody is in transit).
Vector flat_initial_transit(const Problem& problem);
// The flat arrival times of those in transit at t = 0 (initial.y_arrival), block by block; 0
// where a population gives none (its travellers have the renewal residual left).
Vector flat_initial_arrival(const Problem& problem);
// Whether any population has agents in transit at t = 0.
bool starts_in_transit(const Problem& problem);

// The prefix of population p's keys in messages: "" when the problem has one unnamed
// population (its keys are protocol.rho, delays.d, ...), else "population[p + 1]." (1-based, as
// the [[population]] tables of a scenario file).
std::string population_prefix(const Problem& problem, int population);

// Everything about a problem that is cheap to check and that an engine needs in order not to
// fail: sizes, finiteness and ranges of the game, of each population's protocol parameters,
// delays, initial state, mass and rate policy, and of the time grid. Key paths as in scenario
// files ("delays.d[2][0]", "population[2].rate.gamma"). The costly checks that need the analysis
// (admissible rho, Algorithm 1's constants) are in analysis/problem_check.hpp.
void check_problem_structure(const Problem& problem, Violations& out);

}  // namespace popsim
