// validation.csv: header N,replicates,sup_error_mean,sup_error_ci95,mean_path_error; one line
// per population size, ascending; numbers as in trajectory.csv.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/model/problem.hpp"
#include "popsim/validate/meanfield_check.hpp"
#include "popsim/validate/population_errors.hpp"

namespace popsim {

std::string validation_csv(const std::vector<ValidationRow>& rows);

// validation_populations.csv (several populations): N,population,sup_error_mean,sup_error_ci95,
// one line per size and population.
std::string validation_populations_csv(const Problem& problem, const std::vector<Count>& sizes,
                                       const std::vector<std::vector<PopulationError>>& errors);

// summary.json's "populations": per population its name, sup_error_mean per size and slope.
nlohmann::ordered_json population_validation_json(
    const Problem& problem, const std::vector<Count>& sizes,
    const std::vector<std::vector<PopulationError>>& errors);

}  // namespace popsim
