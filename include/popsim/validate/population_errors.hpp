// The agents against the mean field population by population (a problem with several): for
// population q, the mean over replicates of sup over the output grid of ||x^q_N(t) - x^q(t)||_2,
// its 95% interval, and the slope of its log against log N, as for the whole state
// (meanfield_check.hpp).
#pragma once

#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/core/types.hpp"
#include "popsim/ensemble/replicate_store.hpp"
#include "popsim/model/population.hpp"

namespace popsim {

struct PopulationError {
  double sup_error_mean = 0.0;
  double sup_error_ci95 = 0.0;
};

// One entry per population, for the replicates of one population size.
std::vector<PopulationError> population_errors(const ReplicateStore& store,
                                               const Trajectory& reference, const Layout& layout);

// The same for every size's replicates (stores in the order of the sizes).
std::vector<std::vector<PopulationError>> population_errors(
    const std::vector<ReplicateStore>& stores, const Trajectory& reference, const Layout& layout);

// The least-squares slope of log(sup_error_mean) against log N for one population, over the
// sizes (rows of errors: one per size, as population_errors gives them).
double population_slope(const std::vector<Count>& sizes,
                        const std::vector<std::vector<PopulationError>>& errors, int population);

}  // namespace popsim
