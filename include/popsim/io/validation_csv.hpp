// validation.csv: header N,replicates,sup_error_mean,sup_error_ci95,mean_path_error; one line
// per population size, ascending; numbers as in trajectory.csv.
#pragma once

#include <string>
#include <vector>

#include "popsim/validate/meanfield_check.hpp"

namespace popsim {

std::string validation_csv(const std::vector<ValidationRow>& rows);

}  // namespace popsim
