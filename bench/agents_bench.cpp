// Benchmarks of the agent simulators:
//   BM_RandomFloor            one exponential1 + one uniform01: what a switch must draw
//   BM_ExactEvent/n           one event of the exact simulator, n = 3, 10, 30, 100 strategies
//   BM_ExactRates/method/n    the same with the rates' method forced (kernels, GapRates, tree)
//   BM_ExactEventPopulations/P   one event, P = 1 or 2 populations of 3 strategies sharing the
//                             game of BM_ExactEvent/3 (masses 1/P, the same rate)
//   BM_Fig1Exact, BM_Fig1Reference   paper fig1, N = 10^6, T = 10, both simulators
//   BM_ExactScale/N           fig1 T = 10 for N = 10^3 .. 10^7: events/s, transit memory and
//                             peak RSS (run one N per process for a per-N peak:
//                             --benchmark_filter=BM_ExactScale/1000000$)
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../tests/paper_scenarios.hpp"
#include "popsim/agents/detail/exact_engine.hpp"
#include "popsim/agents/simulate.hpp"

namespace popsim {
namespace {

Scenario fig1(Count population, double horizon) {
  Scenario s = testing::paper_fig1(population, horizon);
  s.source = "bench";
  return s;
}

// n-strategy cyclic rock-paper-scissors: i loses a to i+1 and beats i-1 by b. Smith rho at half
// the admissible bound 1 / (b + (n - 2) a), delays |i - j| * 3 / n, an uneven start.
Scenario cyclic(Index n, Count population) {
  const double a = 1.0, b = 2.0;
  Matrix A = Matrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    A(i, (i + 1) % n) = -a;
    A(i, (i + n - 1) % n) = b;
  }
  Scenario s = fig1(population, 1e9);
  s.game = Game::matrix(A, Vector::Zero(n));
  s.populations[0].protocol = Protocol{Smith{0.5 / (b + static_cast<double>(n - 2) * a)}};
  s.populations[0].delays = Delays::abs_diff(n, 3.0 / static_cast<double>(n));
  s.populations[0].x0.resize(n);
  for (Index i = 0; i < n; ++i)
    s.populations[0].x0[i] = 1.0 + 0.5 * std::sin(static_cast<double>(i));
  s.populations[0].x0 /= s.populations[0].x0.sum();
  return s;
}

double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux reports KiB
}

void BM_RandomFloor(benchmark::State& state) {
  Engine engine = stream(1, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(exponential1(engine));
    benchmark::DoNotOptimize(uniform01(engine));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RandomFloor);

void BM_ExactEvent(benchmark::State& state) {
  const Scenario s = cyclic(state.range(0), 1000000);
  Engine rng = stream(1, 0);
  with_exact_engine(s, initial_counts(s.populations[0].x0, s.agents.N), 1.0, rng, [&](auto& sim) {
    while (sim.advance(5.0) != AgentEvent::kNone) {
    }  // warm up: queues filled, rings grown
    const double forever = std::numeric_limits<double>::infinity();
    for (auto _ : state) benchmark::DoNotOptimize(sim.advance(forever));
    state.counters["arrival_share"] =
        static_cast<double>(sim.arrivals()) / static_cast<double>(sim.arrivals() + sim.switches());
    // Candidates rejected by the thinning (no events, but calls timed here): the time per
    // event is the time per call over 1 - null_share.
    const auto calls = static_cast<double>(sim.arrivals() + sim.switches() + sim.rejections());
    state.counters["null_share"] = static_cast<double>(sim.rejections()) / calls;
    return 0;
  });
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExactEvent)->Arg(3)->Arg(10)->Arg(30)->Arg(100);

// BM_ExactEvent's engine with the method of computing the rates forced, whatever
// with_exact_engine would choose: where each one wins (bench/RESULTS.md, session 7).
template <class P, class R>
void time_events(benchmark::State& state, P payoffs, R rates, const Scenario& s) {
  Engine rng = stream(1, 0);
  ExactEngine<P, R> sim(std::move(payoffs), std::move(rates), s.populations[0].delays,
                        initial_counts(s.populations[0].x0, s.agents.N), 1.0, rng);
  while (sim.advance(5.0) != AgentEvent::kNone) {
  }  // warm up, as BM_ExactEvent
  const double forever = std::numeric_limits<double>::infinity();
  for (auto _ : state) benchmark::DoNotOptimize(sim.advance(forever));
  state.SetItemsProcessed(state.iterations());
}

// method 0: the protocol's kernel (every weight recomputed), 1: GapRates, 2: the gain tree.
void BM_ExactRates(benchmark::State& state) {
  const Index n = state.range(1);
  const Scenario s = cyclic(n, 1000000);
  const auto& game = std::get<LinearGame>(s.game.model());
  const auto& smith = std::get<Smith>(s.populations[0].protocol.model());
  if (state.range(0) == 0)
    time_events(state, LinearPayoffs(game, s.agents.N), Smith::Kernel(smith, n), s);
  else if (state.range(0) == 1)
    time_events(state, LinearPayoffs(game, s.agents.N), make_gap_rates(smith, n), s);
  else
    time_events(state, SparseLinearPayoffs(game, s.agents.N), make_gain_tree_rates(smith, n), s);
}
BENCHMARK(BM_ExactRates)
    ->ArgNames({"method", "n"})
    ->ArgsProduct({{0, 1, 2}, {10, 14, 20, 30, 48, 64, 100}});

// cyclic(3) played by P classes of equal mass that share the game (P = 1: cyclic(3) itself).
Scenario cyclic_classes(int classes, Count population) {
  const Scenario s = cyclic(3, population);
  return classes == 1 ? s : testing::classes_sharing(s, classes);
}

void BM_ExactEventPopulations(benchmark::State& state) {
  const Scenario s = cyclic_classes(static_cast<int>(state.range(0)), 1000000);
  Engine rng = stream(1, 0);
  const std::vector<double> lambda(s.populations.size(), 1.0);
  with_exact_engine(s, initial_population_counts(s, s.agents.N), lambda, rng, [&](auto& sim) {
    while (sim.advance(5.0) != AgentEvent::kNone) {
    }  // warm up, as BM_ExactEvent
    const double forever = std::numeric_limits<double>::infinity();
    for (auto _ : state) benchmark::DoNotOptimize(sim.advance(forever));
    return 0;
  });
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExactEventPopulations)->Arg(1)->Arg(2);

template <class Simulate>
void run_fig1(benchmark::State& state, Simulate&& simulate) {
  const Scenario s = fig1(1000000, 10.0);
  std::uint64_t events = 0;
  double wall = 0.0;
  for (auto _ : state) {
    Engine rng = stream(1, 0);
    const SimulationResult result = simulate(s, rng);
    events += result.events;
    wall += result.wall_s;
  }
  state.counters["events_per_s"] = static_cast<double>(events) / wall;
  state.counters["events"] = static_cast<double>(events) / static_cast<double>(state.iterations());
}

void BM_Fig1Exact(benchmark::State& state) {
  run_fig1(state, [](const Scenario& s, Engine& rng) { return simulate_exact(s, s.agents, rng); });
}
BENCHMARK(BM_Fig1Exact)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Fig1Reference(benchmark::State& state) {
  run_fig1(state,
           [](const Scenario& s, Engine& rng) { return simulate_reference(s, s.agents, rng); });
}
BENCHMARK(BM_Fig1Reference)->Unit(benchmark::kMillisecond)->Iterations(1);

// Steps the engine itself (not through simulate_exact) to sample the transit occupancy.
void BM_ExactScale(benchmark::State& state) {
  const Count population = state.range(0);
  const Scenario s = fig1(population, 10.0);
  std::uint64_t events = 0;
  Count peak_in_transit = 0;
  double transit_bytes = 0.0;
  for (auto _ : state) {
    Engine rng = stream(1, 0);
    with_exact_engine(s, initial_counts(s.populations[0].x0, population), 1.0, rng, [&](auto& sim) {
      for (int k = 1; k <= 1000; ++k) {  // 1000 checkpoints, as output_step = 0.01 would give
        while (sim.advance(0.01 * k) != AgentEvent::kNone) {
        }
        sim.resync();
        peak_in_transit = std::max(peak_in_transit, sim.in_transit());
      }
      events += sim.switches() + sim.arrivals();
      transit_bytes = static_cast<double>(sim.transit_bytes());
      return 0;
    });
  }
  state.counters["events_per_s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
  state.counters["peak_in_transit"] = static_cast<double>(peak_in_transit);
  state.counters["transit_bytes_per_agent"] =
      transit_bytes / static_cast<double>(std::max<Count>(peak_in_transit, 1));
  state.counters["peak_rss_MB"] = peak_rss_bytes() / 1e6;
}
BENCHMARK(BM_ExactScale)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Arg(10000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace popsim
