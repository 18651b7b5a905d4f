// The predictive policy's model of the population, deliberately wrong when asked (the
// robustness study of docs/tuning.md): Smith's rho, the delays and the payoffs off by the
// spec's factors.
#pragma once

#include "popsim/model/problem.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

// The problem as the policy believes it to be. Throws InputError (keyed rate.model_*) for a
// model error the game or protocol cannot take.
Problem believed_problem(const Problem& problem, const PredictiveSpec& spec);

}  // namespace popsim
