#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <map>

#include "popsim/analysis/quantities.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/tuning/bench_run.hpp"

namespace popsim {
namespace {

using Equilibria = std::map<std::string, std::vector<Vector>>;

// With several populations the distance is that of dist_ne (quantities.hpp: of the aggregate
// state for classes sharing one game), the transit share that of all agents, and lambda the
// first population's rate (for a shared rate with kappa = 1, the shared lambda itself).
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

// Replicate r's own path (rep >= 0), or the ensemble-mean path (rep < 0): x, the transit share
// and lambda averaged over the replicates, the distance taken of the mean x.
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

void run_meanfields(const BenchSpec& spec, const Equilibria& equilibria, int threads,
                    BenchResults& results) {
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, spec.cases.size(), [&](std::size_t k) {
      const BenchCase& c = spec.cases[k];
      const auto start = std::chrono::steady_clock::now();
      const MeanfieldResult mf = solve_meanfield(c.problem, c.meanfield);
      BenchOutcome& out = results.outcomes[k];
      out.meanfield_path = meanfield_bench_path(c.problem, mf.path, equilibria.at(c.game));
      out.meanfield = path_metrics(out.meanfield_path, spec.thresholds);
      out.mean_wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
  });
}

void run_agents(const BenchSpec& spec, const Equilibria& equilibria, int threads,
                Progress* progress, BenchResults& results) {
  std::vector<AgentRun> runs;
  for (const BenchCase& c : spec.cases) runs.push_back({c.problem, c.agents});
  const std::vector<int> replicates(runs.size(), spec.agents.replicates);
  AgentEnsembles run = run_agent_ensembles(runs, replicates, threads, progress);
  results.events = run.events;
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    const ReplicateStore& store = run.stores[k];
    const Problem& problem = spec.cases[k].problem;
    const std::vector<Vector>& eq = equilibria.at(spec.cases[k].game);
    BenchOutcome& out = results.outcomes[k];
    out.has_agents = true;
    out.agents_path = store_bench_path(problem, store, -1, eq);
    out.agents = path_metrics(out.agents_path, spec.thresholds);
    for (int r = 0; r < store.replicates(); ++r)
      out.replicates_reached +=
          path_metrics(store_bench_path(problem, store, r, eq), spec.thresholds).reached;
  }
}

}  // namespace

BenchResults run_bench(const BenchSpec& spec, int threads, Progress* progress) {
  Equilibria equilibria;
  for (const BenchCase& c : spec.cases)
    if (equilibria.count(c.game) == 0) equilibria[c.game] = problem_equilibria(c.problem);
  BenchResults results;
  results.outcomes.resize(spec.cases.size());
  run_meanfields(spec, equilibria, threads, results);
  if (spec.agents.enabled) run_agents(spec, equilibria, threads, progress, results);
  return results;
}

}  // namespace popsim
