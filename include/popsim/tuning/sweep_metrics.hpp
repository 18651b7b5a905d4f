// What a sweep reports of each point, so that sweep.csv answers questions beyond the final
// state: per path (a replicate, or the mean field) the time-averaged share in transit, the time
// from which the state stays within the equilibrium neighbourhood (as tune-bench measures it;
// the horizon, a lower bound, when never), the late-time oscillation amplitude (max - min of the
// distance to the nearest equilibrium over the last `tail` of the horizon) and the final lambda;
// over an ensemble's replicates, the mean, sd and 95% interval of each.
#pragma once

#include <array>
#include <vector>

#include "popsim/ensemble/replicate_store.hpp"
#include "popsim/tuning/bench_metrics.hpp"
#include "popsim/tuning/bench_spec.hpp"

namespace popsim {

struct SweepMetricOptions {
  BenchThresholds near;  // the neighbourhood: tune-bench's defaults
  double tail = 0.25;    // the late-time window, as a fraction of the horizon, in (0, 1]
};

// One path's numbers. Without a known equilibrium the path never reaches the neighbourhood
// (t_reach is the horizon) and the amplitude is NaN.
struct OnePathMetrics {
  bool reached = false;
  double transit_average = 0.0;  // (1 / T) integral of the transit share (trapezoids)
  double t_reach = 0.0;          // the horizon when not reached: a lower bound
  double tail_amplitude = 0.0;
  double final_lambda = 0.0;
};

OnePathMetrics one_path_metrics(const BenchPath& path, const SweepMetricOptions& options);

// Over R values: mean, sample sd and the half-width of the 95% Student-t interval of the mean
// (NaN for R = 1, and wherever a value is NaN).
struct MetricSummary {
  double mean = 0.0;
  double sd = 0.0;
  double ci95 = 0.0;
};

struct PointMetrics {
  int paths = 0;
  int reached = 0;  // paths that reach the neighbourhood; t_reach is a lower bound unless all do
  MetricSummary transit_average, t_reach, tail_amplitude, final_lambda;
};

PointMetrics point_metrics(const std::vector<OnePathMetrics>& paths);

// Every replicate's path of `store`, its distances to `equilibria` (as dist_ne measures them
// for the problem's populations).
PointMetrics ensemble_point_metrics(const Problem& problem, const ReplicateStore& store,
                                    const std::vector<Vector>& equilibria,
                                    const SweepMetricOptions& options);

// The metrics by name, in the order of the files' columns and keys.
struct SweepMetric {
  const char* name;
  double OnePathMetrics::*value;
  MetricSummary PointMetrics::*summary;
};
inline constexpr std::array<SweepMetric, 4> kSweepMetrics{{
    {"transit_average", &OnePathMetrics::transit_average, &PointMetrics::transit_average},
    {"t_reach", &OnePathMetrics::t_reach, &PointMetrics::t_reach},
    {"tail_amplitude", &OnePathMetrics::tail_amplitude, &PointMetrics::tail_amplitude},
    {"final_lambda", &OnePathMetrics::final_lambda, &PointMetrics::final_lambda},
}};

}  // namespace popsim
