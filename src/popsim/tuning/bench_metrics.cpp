#include "popsim/tuning/bench_metrics.hpp"

namespace popsim {

double trapezoid(const std::vector<Time>& t, const std::vector<double>& values, std::size_t last) {
  double sum = 0.0;
  for (std::size_t r = 1; r <= last && r < t.size(); ++r)
    sum += 0.5 * (values[r] + values[r - 1]) * (t[r] - t[r - 1]);
  return sum;
}

PathMetrics path_metrics(const BenchPath& path, const BenchThresholds& thresholds) {
  PathMetrics m;
  if (path.t.empty()) return m;
  const std::size_t last = path.t.size() - 1;
  const auto inside = [&](std::size_t r) {
    // A NaN distance (no equilibrium known) is never inside.
    return path.distance[r] <= thresholds.distance && path.transit[r] <= thresholds.transit;
  };
  // Walk back from the horizon while the path stays inside: the first row of that final run.
  std::size_t first = last + 1;
  while (first > 0 && inside(first - 1)) --first;
  m.reached = first <= last;
  const std::size_t until = m.reached ? first : last;
  m.t_reach = path.t[until];
  m.transit_integral = trapezoid(path.t, path.transit, until);
  m.final_lambda = path.lambda[last];
  m.final_distance = path.distance[last];
  m.final_transit = path.transit[last];
  return m;
}

}  // namespace popsim
