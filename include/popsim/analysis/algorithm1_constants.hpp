// The constants of the paper's Algorithm 1 and the policy built from a scenario.
#pragma once

#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/rate/policy.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

// B = max over X_ext of ||DF(x)||_2: the spectral norm of A for linear games; for congestion
// games (exponent >= 1) max_i beta_i * exponent, reached at x_i = 1.
double jacobian_bound(const Game& game);

// M = (1 + 2 rho B sqrt(n)) n sqrt(sum_i d_i^2), d_i = sum_j d_ji (paper, proof of Lemma 1).
double algorithm1_M(Index n, double rho, double B, const Delays& delays);

// The scenario's [rate] section as a policy (docs/scenario.md, "Rate policies"); algorithm1
// takes the paper's constants unless M or B are given.
RatePolicy make_rate_policy(const Scenario& scenario);

}  // namespace popsim
