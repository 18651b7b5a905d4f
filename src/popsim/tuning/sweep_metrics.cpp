#include "popsim/tuning/sweep_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "popsim/ensemble/statistics.hpp"
#include "popsim/validate/meanfield_check.hpp"

namespace popsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MetricSummary summary_of(std::vector<double> values) {
  const Summary s = summarize(values);
  const auto count = static_cast<int>(values.size());
  const double ci = count > 1 ? student_t_975(count - 1) * s.sd / std::sqrt(count) : kNaN;
  return {s.mean, s.sd, ci};
}

}  // namespace

OnePathMetrics one_path_metrics(const BenchPath& path, const SweepMetricOptions& options) {
  OnePathMetrics m;
  if (path.t.empty()) return m;
  const std::size_t last = path.t.size() - 1;
  const double span = path.t[last] - path.t[0];
  m.transit_average = span > 0.0 ? trapezoid(path.t, path.transit, last) / span : path.transit[0];
  const PathMetrics reach = path_metrics(path, options.near);
  m.reached = reach.reached;
  m.t_reach = reach.t_reach;
  m.final_lambda = path.lambda[last];
  // The rows of the last `tail` of the horizon; a few ulps of slack keep the row at its start
  // (t = 22.5 of 30 for tail 0.25) whatever the rounding of 30 - 7.5.
  const double from = path.t[last] - options.tail * span * (1.0 + 1e-12);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t r = 0; r <= last; ++r) {
    if (path.t[r] < from) continue;
    if (std::isnan(path.distance[r])) {
      m.tail_amplitude = kNaN;
      return m;
    }
    low = std::min(low, path.distance[r]);
    high = std::max(high, path.distance[r]);
  }
  m.tail_amplitude = high - low;
  return m;
}

PointMetrics point_metrics(const std::vector<OnePathMetrics>& paths) {
  PointMetrics out;
  out.paths = static_cast<int>(paths.size());
  for (const OnePathMetrics& m : paths) out.reached += m.reached ? 1 : 0;
  for (const SweepMetric& metric : kSweepMetrics) {
    std::vector<double> values;
    for (const OnePathMetrics& m : paths) values.push_back(m.*metric.value);
    out.*metric.summary = summary_of(std::move(values));
  }
  return out;
}

PointMetrics ensemble_point_metrics(const Problem& problem, const ReplicateStore& store,
                                    const std::vector<Vector>& equilibria,
                                    const SweepMetricOptions& options) {
  std::vector<OnePathMetrics> paths;
  for (int r = 0; r < store.replicates(); ++r)
    paths.push_back(one_path_metrics(store_bench_path(problem, store, r, equilibria), options));
  return point_metrics(paths);
}

}  // namespace popsim
