// Every check of a problem: its structure (model/problem.hpp) and what needs the analysis: the
// revision scale within the admissible bound, Algorithm 1 only with Smith's protocol and with a
// finite M, periods and windows given where their d_max default would be 0.
#pragma once

#include "popsim/core/error.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

void check_problem(const Problem& problem, Violations& out);

}  // namespace popsim
