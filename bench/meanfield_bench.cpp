// The mean-field solver on the paper's figure 1 over t <= 100 at the default step 0.01 (target:
// under 5 ms on one core), and on the 4-strategy game whose delays are on no step grid.
// Run: build/bench/popsim_bench --benchmark_filter=Meanfield
#include <benchmark/benchmark.h>

#include <string>

#include "bench_paths.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/load.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {
namespace {

Scenario scenario_file(const std::string& relative) {
  return load_scenario(std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/" + relative,
                       {{"time.horizon", "100.0"}, {"meanfield.step", "0.01"}});
}

void run(benchmark::State& state, const Scenario& s) {
  long steps = 0;
  for (auto _ : state) {
    const MeanfieldResult r = solve_meanfield(s);
    steps = r.steps;
    benchmark::DoNotOptimize(r.path.x(r.path.rows() - 1)[0]);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void BM_MeanfieldFig1T100(benchmark::State& state) {
  run(state, scenario_file("paper/fig1.toml"));
}
BENCHMARK(BM_MeanfieldFig1T100)->Unit(benchmark::kMillisecond);

void BM_MeanfieldFig3T100(benchmark::State& state) {
  run(state, scenario_file("paper/fig3.toml"));
}
BENCHMARK(BM_MeanfieldFig3T100)->Unit(benchmark::kMillisecond);

void BM_MeanfieldFourStrategyNonGridT100(benchmark::State& state) {
  run(state, scenario_file("examples/four_strategy_nongrid.toml"));
}
BENCHMARK(BM_MeanfieldFourStrategyNonGridT100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace popsim
