// Benchmarks of the tau-leap simulator:
//   BM_TauLeapFig1/k   paper fig1, N = 10^k (k = 6, 8, 9, 10, 12), tau = 0.002, T = 30 (15000
//                      leaps, midpoint scheme): the cost of a whole run should not depend on N
//                      (binomial draws are O(1) in the trials)
//   BM_TauLeapLeap/n   one leap of an n-strategy cyclic game (n = 3, 10, 30), N = 10^9:
//                      O(n^2) per leap
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "../tests/paper_scenarios.hpp"
#include "popsim/agents/detail/tau_leap_engine.hpp"
#include "popsim/agents/tau_leap.hpp"

namespace popsim {
namespace {

Scenario tau_leap_fig1(Count population) {
  Scenario s = testing::paper_fig1(population, 30.0);
  s.source = "bench";
  s.agents.method = AgentMethod::kTauLeap;
  s.agents.tau = 0.002;
  return s;
}

Count power_of_ten(std::int64_t k) {
  Count n = 1;
  for (std::int64_t i = 0; i < k; ++i) n *= 10;
  return n;
}

void BM_TauLeapFig1(benchmark::State& state) {
  const Scenario s = tau_leap_fig1(power_of_ten(state.range(0)));
  std::uint64_t replicate = 0, events = 0;
  for (auto _ : state) {
    Engine rng = stream(1, replicate++);
    const SimulationResult result = simulate_tau_leap(s, s.agents, rng);
    events = result.events;
    benchmark::DoNotOptimize(result.path.rows());
  }
  const double leaps = std::round(s.time.horizon / s.agents.tau);
  state.counters["N"] = static_cast<double>(s.agents.N);
  state.counters["leaps"] = leaps;
  state.counters["agent_events"] = static_cast<double>(events);
  state.counters["leaps_per_s"] =
      benchmark::Counter(leaps, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TauLeapFig1)->Arg(6)->Arg(8)->Arg(9)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);

// n-strategy cyclic rock-paper-scissors (as bench/agents_bench.cpp's BM_ExactEvent).
Scenario cyclic(Index n) {
  const double a = 1.0, b = 2.0;
  Matrix A = Matrix::Zero(n, n);
  for (Index i = 0; i < n; ++i) {
    A(i, (i + 1) % n) = -a;
    A(i, (i + n - 1) % n) = b;
  }
  Scenario s = tau_leap_fig1(1'000'000'000);
  s.game = Game::matrix(A, Vector::Zero(n));
  s.populations[0].protocol = Protocol{Smith{0.5 / (b + static_cast<double>(n - 2) * a)}};
  s.populations[0].delays = Delays::abs_diff(n, 3.0 / static_cast<double>(n));
  s.populations[0].x0 = Vector::Constant(n, 1.0 / static_cast<double>(n));
  s.populations[0].x0[0] += 0.5 / static_cast<double>(n);
  s.populations[0].x0 /= s.populations[0].x0.sum();
  return s;
}

void BM_TauLeapLeap(benchmark::State& state) {
  const Scenario s = cyclic(state.range(0));
  Engine rng = stream(1, 0);
  with_tau_leap_engine(s, initial_counts(s.populations[0].x0, s.agents.N), 1.0, s.agents.tau,
                       TauLeapScheme::kMidpoint, rng, [&](auto& sim) {
                         double limit = 0.0;
                         for (auto _ : state) {
                           limit += s.agents.tau;
                           benchmark::DoNotOptimize(sim.advance(limit));
                         }
                         return 0;
                       });
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TauLeapLeap)->Arg(3)->Arg(10)->Arg(30);

}  // namespace
}  // namespace popsim
