// One stochastic run of N agents (DESIGN.md section 2): the exact count-based simulator and the
// per-agent reference it is checked and benchmarked against. Both have exactly the law of the
// model for every N; they differ only in cost.
//
// Each agent in the game revises at the jumps of its own Poisson clock of rate lambda(t) and
// switches i -> j with probability rho_ij(p), p = F(c / N) from the in-game counts c; the
// switching agent is out of the game for exactly d_ij and then joins j (at once when d_ij = 0).
// The rate policy observes x = c / N, p = F(x) and the share in transit at every
// k * agents.control_step; the path records the state in force at every k * time.output_step
// (events at that very time included).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "popsim/core/random.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/model/rate/policy.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

struct SimulationResult {
  Trajectory path;                         // shares of N: x (in game), y_to (in transit to i)
  std::vector<RateUpdate> lambda_updates;  // starting with [0, lambda_0]
  std::uint64_t events = 0;                // switches + arrivals
  double wall_s = 0.0;                     // of the simulation loop alone
  bool interrupted = false;                // stopped by SimulationOptions::stop; path is partial
};

struct SimulationOptions {
  // When this flag, or the process-wide stop request of core/interrupt.hpp (SIGINT, SIGTERM),
  // becomes true, the run stops within a few thousand events and returns what it has with
  // interrupted = true.
  const std::atomic<bool>* stop = nullptr;
};

// The exact simulator: in-game counts and one FIFO of arrival times per ordered pair. Draws
// only from `engine` (popsim simulate passes stream(seed, 0), replicate r of an ensemble
// stream(seed, r)). Throws InputError when the scenario cannot be simulated (N < 1, x0 of the
// wrong size or off the simplex, non-positive steps) and RuntimeFailure when the switch rates
// stop being finite (checked at every output and control time).
SimulationResult simulate_exact(const Scenario& scenario, Engine& engine,
                                const SimulationOptions& options = {});

// The obvious per-agent implementation: every agent an object, its revision clock or its
// transit end in one binary heap; every revision (also the null ones) is simulated. Slow,
// simple, and the same law: the baseline of the benchmark and of the statistical tests.
SimulationResult simulate_reference(const Scenario& scenario, Engine& engine,
                                    const SimulationOptions& options = {});

// Initial in-game counts: cumulative rounding, c_i = round(N X_i) - round(N X_{i-1}) with
// X_i = x0_1 + ... + x0_i (X_n taken as 1), so that they sum to N exactly and
// |c_i - N x0_i| < 1.
CountVector initial_counts(const Vector& x0, Count population);

// The checks simulate_exact and simulate_reference make before running.
void check_simulation_inputs(const Scenario& scenario);

}  // namespace popsim
