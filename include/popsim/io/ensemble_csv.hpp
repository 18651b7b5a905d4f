// ensemble.csv: header t,quantity,mean,sd,q05,q50,q95; one line per (row, quantity), rows in
// time order and quantities in trajectory column order; numbers as in trajectory.csv.
#pragma once

#include <string>

#include "popsim/ensemble/statistics.hpp"

namespace popsim {

std::string ensemble_csv(const EnsembleStatistics& statistics);

}  // namespace popsim
