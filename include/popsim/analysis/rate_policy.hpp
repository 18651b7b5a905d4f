// A problem's rate spec as a running policy, with the constants that depend on the game: the
// paper's M and B for Algorithm 1, Smith's rho for the storage function, periods and windows
// that default to multiples of d_max.
#pragma once

#include <functional>
#include <memory>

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

// Rate rules from above (docs/architecture.md): a policy whose rule needs a higher layer (the
// predictive policy needs the mean-field solver) is built by a factory that layer installs,
// once, before any engine runs (control/install.hpp: the program, the Python module and
// tune-bench do it). The factory gets the problem and the population whose rate it governs.
using RateRuleFactory = std::function<std::unique_ptr<RateRule>(const Problem&, int population)>;
void install_rate_rule_factory(std::string_view policy, RateRuleFactory factory);

}  // namespace popsim
