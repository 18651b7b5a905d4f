// Game analysis that a user runs before simulating (`popsim check`): contractivity, the Jacobian
// bound B, the Nash equilibria, the largest admissible revision scale, Algorithm 1's constants.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/delay/delays.hpp"
#include "popsim/game/game.hpp"
#include "popsim/protocol/protocol.hpp"

namespace popsim {

struct Contractivity {
  bool contractive = false;
  // Largest eigenvalue of the symmetric part of DF restricted to the tangent space
  // {z : sum z = 0}: exact for linear games, the maximum over a documented deterministic sample
  // of X_ext otherwise. Contractive when <= 1e-12.
  double eigenvalue = 0.0;
};
Contractivity contractivity(const Game& game);

// Nash equilibria on the simplex, each verified against the Nash inequality to 1e-9:
// all of them by support enumeration for linear games with n <= 10, otherwise a projection /
// extragradient solution (unique for strictly contractive games).
std::vector<Vector> nash_equilibria(const Game& game);

// The largest protocol scale (rho) for which every switch probability row sums to at most 1
// on all of X_ext. Exact for Smith on a linear game (the maximum sits at a vertex of X_ext);
// infinity for logit, whose probabilities are admissible for every eta.
double largest_admissible_scale(const Game& game, const Protocol& protocol);

struct GameAnalysis {
  Index n = 0;
  Contractivity contractivity;
  double B = 0.0;  // max ||DF||_2 over X_ext
  std::vector<Vector> nash_equilibria;
  double rho_max = 0.0;
  bool rho_admissible = false;
  double M = 0.0;  // Algorithm 1's constant (paper's formula)
  double d_max = 0.0;
};
GameAnalysis analyze(const Game& game, const Protocol& protocol, const Delays& delays);

}  // namespace popsim
