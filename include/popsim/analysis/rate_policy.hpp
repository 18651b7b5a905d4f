// A problem's rate spec as a running policy, with the constants that depend on the game: the
// paper's M and B for Algorithm 1, Smith's rho for the storage function, periods and windows
// that default to multiples of d_max.
#pragma once

#include "popsim/model/problem.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim {

// The rate policy of one population (its own rate spec; B is the bound of its block of DF, M is
// the paper's formula with its strategies, rho and delays). The problem must pass check_problem
// (analysis/problem_check.hpp); throws InputError naming the rate key otherwise.
RatePolicy make_rate_policy(const Problem& problem, int population = 0);

// The policy of the problem's shared rate (Problem::shared_rate), governing all populations at
// once: B and M of the whole flat game, Smith's rho of the first population.
RatePolicy make_shared_rate_policy(const Problem& problem);

}  // namespace popsim
