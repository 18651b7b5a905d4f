// sweep.csv: the index of a sweep. One line per point, in sweep order: the value of every swept
// key (as given, CSV-quoted when it holds a comma or a quote), the point's folder, its number
// of replicates and, at the last output time, the mean and sd of every quantity
// (<quantity>_final_mean, <quantity>_final_sd; the union of the points' quantities, empty where
// a point has no such quantity or it is undefined); then `reached`, the replicates that reach
// the equilibrium neighbourhood, and the point's metrics (tuning/sweep_metrics.hpp), each as
// <metric>_mean, <metric>_sd, <metric>_ci95 over the replicates. A mean-field sweep (one path
// per point) has no replicates, <quantity>_final, `reached` as true or false and one column per
// metric.
#pragma once

#include <string>
#include <vector>

#include "popsim/analysis/quantities.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/scenario/sweep.hpp"
#include "popsim/tuning/sweep_metrics.hpp"

namespace popsim {

std::string sweep_csv(const std::vector<SweepAxis>& axes, const std::vector<SweepPoint>& points,
                      const std::vector<EnsembleStatistics>& statistics,
                      const std::vector<PointMetrics>& metrics);

// A path's quantities at its last output time (analysis/quantities.hpp; NaN where undefined).
struct FinalQuantities {
  std::vector<std::string> names;
  std::vector<double> values;
};
FinalQuantities final_quantities(const Trajectory& path, const QuantityContext& context);

std::string meanfield_sweep_csv(const std::vector<SweepAxis>& axes,
                                const std::vector<SweepPoint>& points,
                                const std::vector<FinalQuantities>& finals,
                                const std::vector<OnePathMetrics>& metrics);

// A CSV field: as is, or in double quotes (inner quotes doubled) when it holds , " or a newline.
std::string csv_field(const std::string& text);

}  // namespace popsim
