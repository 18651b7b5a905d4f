// Contractivity of the payoff map (the paper's Definition 1, in differential form): z^T DF(x) z
// <= 0 for every x in X_ext and every tangent direction z (sum z = 0).
#pragma once

#include <vector>
#include "popsim/core/types.hpp"

#include "popsim/model/game.hpp"
#include "popsim/model/population.hpp"

namespace popsim {

struct Contractivity {
  bool contractive = false;
  // Largest eigenvalue of the symmetric part of DF restricted to the tangent space
  // {z : sum z = 0}: exact for linear games, the maximum over a documented deterministic sample
  // of X_ext otherwise. Contractive when <= 1e-12 max(1, B) (B = max ||DF||_2, for rounding).
  double eigenvalue = 0.0;
  bool exact = false;     // linear game (DF constant): one evaluation is the whole answer
  Index sample_size = 0;  // states of X_ext at which DF was evaluated
};
Contractivity contractivity(const Game& game);
// Of a multi-population game on its flat state: the symmetric part of DF on the product of the
// populations' tangent spaces (each population's z^q summing to 0); nonlinear maps sampled over
// the product of the populations' X_ext (each scaled by its mass).
Contractivity contractivity(const Game& game, const Layout& layout,
                            const std::vector<double>& masses);

}  // namespace popsim
