// Random transit times (issue 17's targets), each measured against the fixed delays of the same
// means in the same run (the machine is shared: only ratios within one run mean anything):
//   BM_Fig1ExactLaw/<law>    the exact simulator on fig1, N = 10^6, T = 10: events/s with law
//                            0 fixed (the FIFOs), 1 exponential (counted stages), 2 Erlang
//                            k = 4, 3 lognormal cv 0.5, 4 Erlang k = 2 (the calendar queue of
//                            arrival times; transit_store.hpp chooses). Target: exponential or
//                            Erlang >= 50% of fixed, lognormal >= 35%. `events` are switches and
//                            arrivals, not stage completions.
//   BM_MeanfieldFig1Law/<law>/<k> the mean field on fig1, T = 100, step 0.01 / 2^k: law 0 fixed,
//                            2 Erlang k = 4 (chain trick); counter `error`, the sup distance of
//                            x to the same law at step 0.00125 (the accuracy the time buys).
//                            Target: Erlang under 3x fixed at the same accuracy (fixed at step
//                            0.01 has error 2e-12; Erlang, its chains propagated exactly over
//                            each step, 4e-12 at 0.01 and 7e-13 at 0.005).
// Run: build/bench/popsim_bench --benchmark_filter='Law/'
#include <benchmark/benchmark.h>

#include <algorithm>

#include "../tests/paper_scenarios.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim {
namespace {

TransitLaw law_number(std::int64_t k) {
  switch (k) {
    case 1:
      return TransitLaw::exponential();
    case 2:
      return TransitLaw::erlang(4);
    case 3:
      return TransitLaw::lognormal(0.5);
    case 4:
      return TransitLaw::erlang(2);
    default:
      return TransitLaw::fixed();
  }
}

void BM_Fig1ExactLaw(benchmark::State& state) {
  Scenario s = testing::paper_fig1(1000000, 10.0);
  s.source = "bench";
  s.populations[0].delays.law = law_number(state.range(0));
  std::uint64_t events = 0;
  double wall = 0.0;
  for (auto _ : state) {
    Engine rng = stream(1, 0);
    const SimulationResult result = simulate_exact(s, s.agents, rng);
    events += result.events;
    wall += result.wall_s;
  }
  state.counters["events_per_s"] = static_cast<double>(events) / wall;
  state.counters["events"] = static_cast<double>(events) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Fig1ExactLaw)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_MeanfieldFig1Law(benchmark::State& state) {
  Scenario s = testing::paper_fig1(1000, 100.0);
  s.populations[0].delays.law = law_number(state.range(0));
  const double step = 0.01 / static_cast<double>(1 << state.range(1));
  long steps = 0;
  Trajectory path;
  for (auto _ : state) {
    MeanfieldResult r = solve_meanfield(s, MeanfieldSpec{step});
    steps = r.steps;
    benchmark::DoNotOptimize(r.path.x(r.path.rows() - 1)[0]);
    path = std::move(r.path);
  }
  const Trajectory fine = solve_meanfield(s, MeanfieldSpec{0.00125}).path;
  double error = 0.0;
  for (Index r = 0; r < std::min(path.rows(), fine.rows()); ++r)
    error = std::max(error, (path.x(r) - fine.x(r)).cwiseAbs().maxCoeff());
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["error"] = error;
}
BENCHMARK(BM_MeanfieldFig1Law)
    ->Args({0, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({2, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace popsim
