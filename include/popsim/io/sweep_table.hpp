// sweep.csv: the index of a sweep. One line per point, in sweep order: the value of every swept
// key (as given, CSV-quoted when it holds a comma or a quote), the point's folder, its number
// of replicates and, at the last output time, the mean and sd of every quantity
// (<quantity>_final_mean, <quantity>_final_sd; the union of the points' quantities, empty where
// a point has no such quantity or it is undefined).
#pragma once

#include <string>
#include <vector>

#include "popsim/ensemble/statistics.hpp"
#include "popsim/scenario/sweep.hpp"

namespace popsim {

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleStatistics>& statistics);

// A CSV field: as is, or in double quotes (inner quotes doubled) when it holds , " or a newline.
std::string csv_field(const std::string& text);

}  // namespace popsim
