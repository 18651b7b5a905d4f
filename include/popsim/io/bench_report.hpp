// The tables and curves of popsim tune-bench (docs/outputs.md).
#pragma once

#include <string>

#include "popsim/tuning/bench_run.hpp"

namespace popsim {

// tune_bench.csv: one row per game, policy and mode (meanfield | agents).
std::string bench_csv(const BenchSpec& spec, const BenchResults& results);
// tune_bench.md: the same as a markdown table, "> T" where the neighbourhood was not reached.
std::string bench_markdown(const BenchSpec& spec, const BenchResults& results);
// curves.csv (game,policy,mode,t,distance,transit,lambda) on a log-thinned grid, for the figure.
std::string bench_curves_csv(const BenchSpec& spec, const BenchResults& results);

}  // namespace popsim
