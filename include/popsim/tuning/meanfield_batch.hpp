// Several mean-field solves at once, in parallel over the problems on `threads` threads
// (ensemble/thread_pool.hpp): the points of `popsim meanfield --sweep` and the cases of tune-bench.
// Each solve is the one solve_meanfield() gives alone, whatever the threads.
#pragma once

#include <exception>
#include <vector>

#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

struct MeanfieldRun {
  const Problem* problem;
  MeanfieldSpec spec;
};

struct MeanfieldOutcome {
  MeanfieldResult result;  // empty when the solve failed
  double wall_s = 0.0;     // seconds this solve took
  std::exception_ptr failure;
};

// One outcome per run, in order; a failing solve does not stop the others, so that the caller
// can report the first failure in its own order and terms.
std::vector<MeanfieldOutcome> solve_meanfields(const std::vector<MeanfieldRun>& runs, int threads);

}  // namespace popsim
