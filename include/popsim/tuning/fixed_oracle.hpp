// tune-bench's fixed-oracle: the best fixed rate in hindsight, the rate an adaptive policy must
// beat. A search over lambda on the mean field of the case itself: 17 rates spaced
// geometrically over [lambda_min, lambda], then 8 golden-section steps in log lambda between
// the best one's neighbours, each a full mean-field solve to the bench's horizon; the rate
// whose path reaches the neighbourhood first (tuning/bench_metrics.hpp) wins, an unreached
// path ranking after every reached one by its final distance.
#pragma once

#include <vector>

#include "popsim/tuning/bench_metrics.hpp"
#include "popsim/tuning/bench_spec.hpp"

namespace popsim {

// The case at a fixed rate lambda: the game's shared rate, or every population's own at
// lambda times its rate_scale (c.oracle's; all 1 without).
BenchCase with_fixed_rate(BenchCase c, double lambda);

struct OracleResult {
  double lambda = 0.0;
  PathMetrics metrics;  // of the mean field at that rate
  int solves = 0;
};

// The search for case c (c.oracle set) on `threads` threads; deterministic whatever the threads.
OracleResult fixed_oracle(const BenchCase& c, const BenchThresholds& thresholds,
                          const std::vector<Vector>& equilibria, int threads);

}  // namespace popsim
