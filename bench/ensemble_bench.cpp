// Ensemble scaling: R = 64 replicates of fig1 with N = 10^4 on 1 and 2 threads; the
// 2-thread run should take at most 1/1.8 of the 1-thread time. And the reduction: statistics
// of a synthetic ensemble (exact quantiles over R replicates at every output time).
//   build/popsim_bench --benchmark_filter=Ensemble
#include <benchmark/benchmark.h>
#include <oneapi/tbb/task_arena.h>

#include <time.h>

#include <algorithm>
#include <numeric>
#include <optional>
#include <string>

#include "bench_paths.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/ensemble/agent_ensembles.hpp"
#include "popsim/ensemble/statistics.hpp"
#include "popsim/scenario/load.hpp"

namespace popsim {
namespace {

const std::string kFig1 = std::string(POPSIM_SOURCE_DIR) + "/tools/scenarios/paper/fig1.toml";

// fig1 with N agents (10^4 unless told), or nullopt (and the benchmark skipped) when it
// cannot be loaded.
std::optional<Scenario> fig1_or_skip(benchmark::State& state, const std::string& agents = "10000") {
  try {
    return load_scenario(kFig1, {{"agents.N", agents}});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return std::nullopt;
  }
}

// R replicates of fig1 with N agents on state.range(0) threads.
void run_fig1_ensemble(benchmark::State& state, int replicates, const std::string& agents) {
  const int threads = static_cast<int>(state.range(0));
  const std::optional<Scenario> loaded = fig1_or_skip(state, agents);
  if (!loaded) return;
  const Scenario& scenario = *loaded;
  std::uint64_t events = 0;
  for (auto _ : state) {
    const AgentEnsembles run = run_agent_ensembles({scenario.agent_run()}, {replicates}, threads);
    events += run.events;
    benchmark::DoNotOptimize(run.stores.front().x(0, 0));
  }
  state.counters["replicates_per_s"] =
      benchmark::Counter(replicates, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}
// 1 and 2 threads, one run per repetition, wall clock.
void thread_scaling(benchmark::internal::Benchmark* b) {
  b->Arg(1)->Arg(2)->Iterations(1)->Repetitions(3)->UseRealTime()->Unit(benchmark::kSecond);
}

void BM_EnsembleFig1(benchmark::State& state) {
  run_fig1_ensemble(state, 64, "10000");
}
BENCHMARK(BM_EnsembleFig1)->Apply(thread_scaling);

// Fewer, longer replicates: R = 16 of fig1 with N = 2 x 10^5 (T = 30), the 2-thread speed-up
// of issue 18 (target 1.9x): 8 replicates per thread, so an uneven split shows.
void BM_EnsembleFig1Large(benchmark::State& state) {
  run_fig1_ensemble(state, 16, "200000");
}
BENCHMARK(BM_EnsembleFig1Large)->Apply(thread_scaling);

// The same run with each replicate's CPU time charged to the pool thread that ran it. On a
// shared machine the wall time above also measures the neighbours; busy_max_s, the CPU time
// of the busiest thread, is what the wall time would be on idle cores (plus scheduling), and
// busy_sum_s against the 1-thread run shows whether threads slow each other down.
double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void BM_EnsembleFig1Busy(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const std::optional<Scenario> loaded = fig1_or_skip(state);
  if (!loaded) return;
  const Scenario& scenario = *loaded;
  std::vector<double> busy(static_cast<std::size_t>(threads), 0.0);
  for (auto _ : state) {
    const auto stores =
        run_ensembles({{64, scenario.agents.seed}}, threads, [&](int, int, Engine& e) {
          const double start = thread_cpu_s();
          Trajectory path = simulate_exact(scenario, scenario.agents, e).path;
          busy[static_cast<std::size_t>(tbb::this_task_arena::current_thread_index())] +=
              thread_cpu_s() - start;
          return path;
        });
    benchmark::DoNotOptimize(stores.front().x(0, 0));
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["busy_max_s"] = *std::max_element(busy.begin(), busy.end()) / iterations;
  state.counters["busy_sum_s"] = std::accumulate(busy.begin(), busy.end(), 0.0) / iterations;
}
BENCHMARK(BM_EnsembleFig1Busy)->Apply(thread_scaling);

// A synthetic 3-strategy path of `rows` rows.
Trajectory synthetic_path(Engine& engine, Index rows) {
  Trajectory path(3);
  path.reserve(rows);
  Vector x(3), y = Vector::Zero(3);
  for (Index k = 0; k < rows; ++k) {
    const double u = uniform01(engine);
    x << 0.2 + 0.3 * u, 0.3, 0.5 - 0.3 * u;
    path.append(static_cast<double>(k) / 10.0, x, y, 1.0);
  }
  return path;
}

void BM_EnsembleStatistics(benchmark::State& state) {
  const auto replicates = static_cast<int>(state.range(0));
  const Index rows = 1001;
  const ReplicateStore store = run_ensemble(
      replicates, 1, 1, [&](Engine& engine, int) { return synthetic_path(engine, rows); });
  const Game game = Game::rps(1.0, 2.0);
  const Protocol protocol{Smith{0.25}};
  const std::vector<Vector> equilibria{Vector::Constant(3, 1.0 / 3.0)};
  for (auto _ : state) {
    const EnsembleStatistics stats =
        ensemble_statistics(store, {game, protocol, equilibria}, static_cast<int>(state.range(1)));
    benchmark::DoNotOptimize(stats.cells.data());
  }
  state.counters["values_per_s"] = benchmark::Counter(
      static_cast<double>(replicates) * rows * 10, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EnsembleStatistics)->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace popsim
