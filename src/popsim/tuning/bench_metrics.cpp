#include "popsim/tuning/bench_metrics.hpp"

#include "popsim/analysis/quantities.hpp"

namespace popsim {

BenchPath meanfield_bench_path(const Problem& problem, const Trajectory& path,
                               const std::vector<Vector>& equilibria) {
  BenchPath out;
  for (Index r = 0; r < path.rows(); ++r) {
    out.t.push_back(path.time(r));
    out.distance.push_back(distance_to_nearest(measured_state(problem, path.x(r)), equilibria));
    out.transit.push_back(path.y(r).sum());
    out.lambda.push_back(path.lambda(r));
  }
  return out;
}

BenchPath store_bench_path(const Problem& problem, const ReplicateStore& store, int rep,
                           const std::vector<Vector>& equilibria) {
  BenchPath out;
  const Index n = store.strategies();
  const int first = rep < 0 ? 0 : rep, last = rep < 0 ? store.replicates() : rep + 1;
  const double count = last - first;
  Vector x(n);
  for (Index row = 0; row < store.rows(); ++row) {
    x.setZero();
    double transit = 0.0, lambda = 0.0;
    for (int r = first; r < last; ++r) {
      x += Eigen::Map<const Vector>(store.x(r, row), n);
      transit += Eigen::Map<const Vector>(store.y(r, row), n).sum();
      lambda += store.lambda(r, row);
    }
    out.t.push_back(store.time(row));
    out.distance.push_back(distance_to_nearest(measured_state(problem, x / count), equilibria));
    out.transit.push_back(transit / count);
    out.lambda.push_back(lambda / count);
  }
  return out;
}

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
