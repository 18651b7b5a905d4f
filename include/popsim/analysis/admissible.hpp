// The largest admissible revision scale: the protocol's switch probabilities out of every
// strategy must sum to at most 1 on all of X_ext (the paper's eq. 8).
#pragma once

#include <vector>

#include "popsim/model/game.hpp"
#include "popsim/model/population.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

struct AdmissibleScale {
  double value = 0.0;  // +infinity when no scale can violate the bound (logit, constant F)
  bool exact = false;  // false: maximum over a deterministic sample of X_ext plus refinement
};
// Exact where the protocol's largest row sum peaks at a vertex of X_ext (Smith on linear and
// congestion games); infinity for logit, whose probabilities are admissible for every eta.
AdmissibleScale admissible_scale(const Game& game, const Protocol& protocol);
double largest_admissible_scale(const Game& game, const Protocol& protocol);

// The same for one population of several, on the flat game of all of them (problem.hpp's
// flat_game): its switch probabilities over every state of every population (each population's
// in-game mass at most its mass m_q). Exact (the product of the populations' vertices) where the
// one-population bound is, and when there are at most 2 10^5 such vertices; sampled otherwise.
AdmissibleScale admissible_scale(const Game& game, const Protocol& protocol, const Layout& layout,
                                 const std::vector<double>& masses, int population);

// The scale is admissible when it is at most rho_max up to a relative 1e-12 (so that a decimal
// rounding of an exact bound such as 1/3 is accepted).
bool scale_is_admissible(double scale, double rho_max);

}  // namespace popsim
