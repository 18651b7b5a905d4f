#include <map>

#include "popsim/analysis/quantities.hpp"
#include "popsim/control/install.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/tuning/bench_run.hpp"
#include "popsim/tuning/fixed_oracle.hpp"
#include "popsim/tuning/meanfield_batch.hpp"

namespace popsim {
namespace {

using Equilibria = std::map<std::string, std::vector<Vector>>;

void run_meanfields(const BenchSpec& spec, const Equilibria& equilibria, int threads,
                    BenchResults& results) {
  std::vector<MeanfieldRun> runs;
  for (const BenchCase& c : spec.cases) runs.push_back({&c.problem, c.meanfield});
  std::vector<MeanfieldOutcome> solved = solve_meanfields(runs, threads);
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    if (solved[k].failure) std::rethrow_exception(solved[k].failure);
    BenchOutcome& out = results.outcomes[k];
    out.meanfield_path = meanfield_bench_path(spec.cases[k].problem, solved[k].result.path,
                                              equilibria.at(spec.cases[k].game));
    out.meanfield = path_metrics(out.meanfield_path, spec.thresholds);
    out.mean_wall_s = solved[k].wall_s;
    out.meanfield_work = solved[k].result.rate_work;
  }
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

BenchResults run_bench(BenchSpec& spec, int threads, Progress* progress) {
  install_control_policies();
  Equilibria equilibria;
  for (const BenchCase& c : spec.cases)
    if (equilibria.count(c.game) == 0) equilibria[c.game] = problem_equilibria(c.problem);
  BenchResults results;
  results.outcomes.resize(spec.cases.size());
  for (std::size_t k = 0; k < spec.cases.size(); ++k) {
    BenchCase& c = spec.cases[k];
    if (!c.oracle) continue;
    const OracleResult found = fixed_oracle(c, spec.thresholds, equilibria.at(c.game), threads);
    c = with_fixed_rate(std::move(c), found.lambda);
    results.outcomes[k].oracle_solves = found.solves;
  }
  run_meanfields(spec, equilibria, threads, results);
  if (spec.agents.enabled) run_agents(spec, equilibria, threads, progress, results);
  return results;
}

}  // namespace popsim
