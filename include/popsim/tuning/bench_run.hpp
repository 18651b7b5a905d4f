// Running a tune-bench: every case in the mean field and as an ensemble of agents, and the
// tables and curves written from the results.
#pragma once

#include <string>
#include <vector>

#include "popsim/ensemble/progress.hpp"
#include "popsim/tuning/bench_metrics.hpp"
#include "popsim/tuning/bench_spec.hpp"

namespace popsim {

struct BenchOutcome {
  PathMetrics meanfield;
  BenchPath meanfield_path;
  bool has_agents = false;
  // The ensemble-mean path: x and the transit share averaged over the replicates at every
  // output time, its distance to the equilibria; lambda averaged likewise.
  PathMetrics agents;
  BenchPath agents_path;
  int replicates_reached = 0;  // replicates whose own path reaches the neighbourhood
  double mean_wall_s = 0.0;    // mean-field solve time
  // The policy's own decisions in the mean field (the predictive policy; 0 for the others).
  RuleWork meanfield_work;
  int oracle_solves = 0;  // fixed-oracle: the mean-field solves of its search
};

struct BenchResults {
  std::vector<BenchOutcome> outcomes;  // one per spec.cases entry
  std::uint64_t events = 0;            // agent events over every replicate
};

// Mean fields in parallel over the cases, then one pool of agent ensembles (replicate r of a
// case draws from stream(seed, r)); results do not depend on `threads`.
// The fixed-oracle cases' rates are searched first (fixed_oracle.hpp); `spec` receives them.
// Installs the control layer's policies (control/install.hpp).
BenchResults run_bench(BenchSpec& spec, int threads, Progress* progress);

}  // namespace popsim
