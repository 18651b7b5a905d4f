// The constants of the paper's Algorithm 1 (section III and the proof of Lemma 1).
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"

namespace popsim {

// B = max over X_ext of ||DF(x)||_2: the spectral norm of A for linear games; for congestion
// games (exponent >= 1) max_i beta_i * exponent, reached at x_i = 1; for a callable game the
// maximum over a deterministic sample of X_ext (sampling.hpp).
double jacobian_bound(const Game& game);

// M = (1 + 2 rho B sqrt(n)) n sqrt(sum_i d_i^2), d_i = sum_j d_ji (paper, proof of Lemma 1).
double algorithm1_M(Index n, double rho, double B, const Delays& delays);

}  // namespace popsim
