// Benchmarks for the suite runner (tools/bench, tools/bench_suite.py): the paper's figure 1,
// loaded from its scenario file, run once per benchmark by the exact simulator and by the
// per-agent reference, for the exact-vs-reference rows of bench/RESULTS.md. The suite runs one
// benchmark per process:
//   build/bench/popsim_bench --benchmark_filter='^BM_SuiteFig1Exact/1000000/10$'
// Arguments: N, then the horizon T. The reported time is the simulation loop alone (the
// simulator's own wall_s, as summary.json has it), without loading or writing anything.
#include <benchmark/benchmark.h>

#include <exception>
#include <string>

#include "bench_paths.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/scenario/load.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {
namespace {

const std::string kFig1 = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/paper/fig1.toml";

template <class Simulate>
void run_fig1(benchmark::State& state, Simulate&& simulate) {
  Scenario scenario;
  try {
    scenario = load_scenario(kFig1, {{"agents.N", std::to_string(state.range(0))},
                                     {"time.horizon", std::to_string(state.range(1))}});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::uint64_t events = 0;
  double wall_s = 0.0;
  for (auto _ : state) {
    Engine rng = stream(scenario.agents.seed, 0);
    const SimulationResult result = simulate(scenario, rng);
    state.SetIterationTime(result.wall_s);
    events += result.events;
    wall_s += result.wall_s;
  }
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["events"] = static_cast<double>(events) / iterations;
  state.counters["wall_s"] = wall_s / iterations;
  state.counters["events_per_s"] = static_cast<double>(events) / wall_s;
}

void BM_SuiteFig1Exact(benchmark::State& state) {
  run_fig1(state, [](const Scenario& s, Engine& rng) { return simulate_exact(s, s.agents, rng); });
}

void BM_SuiteFig1Reference(benchmark::State& state) {
  run_fig1(state,
           [](const Scenario& s, Engine& rng) { return simulate_reference(s, s.agents, rng); });
}

// N = 10^3 .. 10^6 at T = 10 (the suite's --quick mode takes the small ones).
void fig1_sizes(benchmark::internal::Benchmark* b) {
  for (long n = 1000; n <= 1000000; n *= 10) b->Args({n, 10});
  b->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_SuiteFig1Exact)->Apply(fig1_sizes);
BENCHMARK(BM_SuiteFig1Reference)->Apply(fig1_sizes);

}  // namespace
}  // namespace popsim
