// The constants of the paper's Algorithm 1 (section III and the proof of Lemma 1).
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/population.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

// B = max over X_ext of ||DF(x)||_2: the spectral norm of A for linear games; for congestion
// games (exponent >= 1) max_i beta_i * exponent, reached at x_i = 1; for a callable game the
// maximum over a deterministic sample of X_ext (sampling.hpp).
double jacobian_bound(const Game& game);
// The same for the rows of one population's block (its payoffs' dependence on every
// population's state).
double jacobian_bound(const Game& game, const Block& rows);

// What a rate policy reasons with about the agents it governs: their strategies, protocol,
// delays and B.
struct GovernedConstants {
  Index strategies;
  Protocol protocol;
  Delays delays;
  double B;
};

// For population q's own policy: its strategies, protocol and delays; B of the payoffs it sees
// (classes sharing a game see F of the aggregate, so the game's own bound, and identical classes
// tune exactly as one population; in a block game, the bound of its rows of DF over the whole
// state).
GovernedConstants population_constants(const Problem& problem, int population);
// For one policy shared by every population (problem.shared_rate). Classes sharing a game: it
// observes the aggregate over the game's strategies, so the game's n and B, entrywise the
// longest of the classes' delays and Smith with the largest rho when all revise by Smith (M and
// d_max grow with each, so the constants bound every class). A block game: the flat state's.
GovernedConstants shared_constants(const Problem& problem);

// M = (1 + 2 rho B sqrt(n)) n sqrt(sum_i d_i^2), d_i = sum_j d_ji (paper, proof of Lemma 1).
double algorithm1_M(Index n, double rho, double B, const Delays& delays);

}  // namespace popsim
