// The numbers tune-bench reports for one path (mean field, or the mean path of an ensemble).
#pragma once

#include <vector>

#include "popsim/core/trajectory.hpp"
#include "popsim/core/types.hpp"
#include "popsim/ensemble/replicate_store.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/tuning/bench_spec.hpp"

namespace popsim {

// A path on the output grid, reduced to what the metrics need.
struct BenchPath {
  std::vector<Time> t;
  std::vector<double> distance;  // to the nearest Nash equilibrium
  std::vector<double> transit;   // share of the population in transit
  std::vector<double> lambda;    // rate in force
};

struct PathMetrics {
  bool reached = false;
  // The first output time from which on every output time up to the horizon lies within the
  // neighbourhood; when !reached, the horizon (a lower bound of the time).
  Time t_reach = 0.0;
  // Integral of the transit share from 0 to t_reach (trapezoidal rule on the output grid).
  double transit_integral = 0.0;
  double final_lambda = 0.0;
  double final_distance = 0.0;
  double final_transit = 0.0;
};

PathMetrics path_metrics(const BenchPath& path, const BenchThresholds& thresholds);

// A mean-field path reduced for the metrics, its distance to the nearest of `equilibria`. With
// several populations the distance is that of dist_ne (analysis/quantities.hpp: of the
// aggregate state for classes sharing one game), the transit share that of all agents, and
// lambda the first population's rate (for a shared rate with kappa = 1, the shared lambda).
BenchPath meanfield_bench_path(const Problem& problem, const Trajectory& path,
                               const std::vector<Vector>& equilibria);
// Replicate r's own path (rep >= 0), or the ensemble-mean path (rep < 0): x, the transit share
// and lambda averaged over the replicates, the distance taken of the mean x.
BenchPath store_bench_path(const Problem& problem, const ReplicateStore& store, int rep,
                           const std::vector<Vector>& equilibria);

// Trapezoidal integral of `values` over `t` from t[0] up to and including row `last`.
double trapezoid(const std::vector<Time>& t, const std::vector<double>& values, std::size_t last);

}  // namespace popsim
