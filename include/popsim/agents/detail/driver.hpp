// The loop both agent simulators share: run events up to the next checkpoint (an output time
// k * output_step or a control time k * control_step, whichever comes first), then let the
// policy observe and record the row. Events at a checkpoint's very time are processed before
// it, so a row is the state in force at its time; a control tick at the same time as an
// output is applied first, so the row shows the rate in force from that time on. Which comes
// first, and whether they coincide, is decided on the grids' common clock (time_grid.hpp), so
// that a rounding difference between the two grids' times never reorders them.
//
// A simulator provides advance(limit) -> AgentEvent, resync(), set_rates(RateControl),
// counts(), in_transit(), in_transit_to(CountVector&) and population().
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>

#include "popsim/agents/detail/event.hpp"
#include "popsim/agents/detail/time_grid.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim {

namespace driver_detail {

// How many events run between two looks at the stop flag.
inline constexpr int kStopCheckInterval = 4096;

// The caller's flag, or the process-wide request (SIGINT, SIGTERM: core/interrupt.hpp).
inline bool stop_requested(const std::atomic<bool>* stop) {
  return (stop != nullptr && stop->load(std::memory_order_relaxed)) || popsim::stop_requested();
}

// Runs every event up to and including time t; false when stopped first. The flag is looked
// at here on entry (every checkpoint) and every kStopCheckInterval events.
template <class Simulator>
bool run_until(Simulator& sim, Time t, std::uint64_t& events, const std::atomic<bool>* stop) {
  if (stop_requested(stop)) return false;
  for (;;) {
    for (int k = 0; k < kStopCheckInterval; ++k) {
      const AgentEvent event = sim.advance(t);
      if (event == AgentEvent::kNone) return true;
      events += counts_as_event(event) ? 1 : 0;
    }
    if (stop_requested(stop)) return false;
  }
}

template <class Simulator>
void shares_of(const Simulator& sim, Vector& x) {
  const double population = static_cast<double>(sim.population());
  for (Index i = 0; i < x.size(); ++i) x[i] = static_cast<double>(sim.counts()[i]) / population;
}

}  // namespace driver_detail

namespace driver_detail {

// Each population's share of all agents in transit: its strategies' counts in transit over N.
inline void transit_by_population(const Layout& layout, const CountVector& transit_to,
                                  double population, std::vector<double>& out) {
  for (int q = 0; q < layout.populations(); ++q) {
    const Block& b = layout.block(q);
    Count sum = 0;
    for (Index i = b.offset; i < b.offset + b.size; ++i) sum += transit_to[i];
    out[static_cast<std::size_t>(q)] = static_cast<double>(sum) / population;
  }
}

}  // namespace driver_detail

template <class Simulator>
SimulationResult run_on_grid(Simulator& sim, const Problem& problem, const AgentSpec& agents,
                             RateControl& rates, const SimulationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Index n = problem.strategies();
  const Game game = flat_game(problem);
  const Layout layout = problem.layout();
  const int populations = layout.populations();
  const TimeGrid outputs(problem.time.output_step, problem.time.horizon);
  const TimeGrid controls(agents.control_step, problem.time.horizon);
  // check_agents refuses steps without a common clock.
  const GridClock clock = common_clock(problem.time.output_step, agents.control_step).value();
  const double population = static_cast<double>(sim.population());
  SimulationResult result;
  result.path = Trajectory(n, populations);
  result.path.reserve(outputs.points());
  Vector x(n), p(n), y(n);
  CountVector transit_to(n);
  std::vector<double> transit(static_cast<std::size_t>(populations)), lambda(transit.size());
  std::int64_t next_output = 0, next_control = 0;
  Time t = 0.0;  // never decreases
  while (next_output < outputs.points()) {
    // Positions on the common clock (ticks after the last output are never used).
    const std::int64_t output_tick = next_output * clock.first_ticks;
    const std::int64_t control_tick = next_control * clock.second_ticks;
    const bool output_due = output_tick <= control_tick;
    const bool control_due = control_tick <= output_tick;
    const Time t_output = outputs.time(next_output);
    const Time t_control = controls.time(next_control);
    // When both are due their times agree up to rounding; the later one keeps the clock from
    // going back. Each keeps its own grid's time as its label (the mean field's rows have the
    // output grid's).
    t = std::max({t, output_due ? t_output : 0.0, control_due ? t_control : 0.0});
    if (!driver_detail::run_until(sim, t, result.events, options.stop)) {
      result.interrupted = true;
      break;
    }
    sim.resync();
    driver_detail::shares_of(sim, x);
    if (control_due) {
      game.payoff(x, p);
      if (populations == 1) {
        transit[0] = static_cast<double>(sim.in_transit()) / population;
      } else {
        sim.in_transit_to(transit_to);
        driver_detail::transit_by_population(layout, transit_to, population, transit);
      }
      bool changed = false;
      // An engine that knows its agents' arrival times shows them to a predicting policy.
      if constexpr (requires { sim.transit_view(t_control); }) {
        const auto view = sim.transit_view(t_control);
        changed =
            rates.observe(t_control, x, p, transit.data(), populations == 1 ? &view : nullptr);
      } else {
        changed = rates.observe(t_control, x, p, transit.data());
      }
      if (changed) sim.set_rates(rates);
      ++next_control;
    }
    if (output_due) {
      sim.in_transit_to(transit_to);
      for (Index i = 0; i < n; ++i) y[i] = static_cast<double>(transit_to[i]) / population;
      for (int q = 0; q < populations; ++q) lambda[static_cast<std::size_t>(q)] = rates.lambda(q);
      result.path.append(t_output, x, y, lambda.data());
      ++next_output;
    }
  }
  for (int q = 0; q < populations; ++q) result.rate_updates.push_back(rates.updates(q));
  result.lambda_updates = result.rate_updates.front();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace popsim
