#include "popsim/agents/tau_leap.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/initial_transit.hpp"
#include "popsim/agents/detail/run_setup.hpp"
#include "popsim/agents/detail/tau_leap_engine.hpp"
#include "popsim/core/error.hpp"

namespace popsim {

namespace {

constexpr double kMaxLeaps = 1e9;
constexpr double kMaxBucketSlots = 1e8;  // 800 MB of counts
// How far from a whole number step / tau may be (rounding of decimal inputs only).
constexpr double kMultipleTolerance = 1e-9;

// step = r tau with r a whole number >= 1, and the grid of step drifts from the grid of tau by
// less than a hundredth of a leap up to the horizon.
bool is_multiple(const Problem& problem, double tau, double step) {
  const double ratio = step / tau;
  const double whole = std::round(ratio);
  const double gap = std::abs(ratio - whole);
  const double points = problem.time.horizon / step;
  return whole >= 1.0 && gap <= kMultipleTolerance * whole && gap * points <= 0.01;
}

std::string not_a_multiple(const char* key, double step, double tau) {
  return fmt::format(
      "{} = {} must be a whole multiple of agents.tau = {} (within 1e-9 "
      "relative), so that every row and control time ends a leap; {} / {} = "
      "{:.12g}",
      key, step, tau, step, tau, step / tau);
}

}  // namespace

void check_tau_leap(const Problem& problem, const AgentSpec& agents, Violations& out) {
  const double tau = agents.tau;
  const auto fail = [&](std::string what) { out.push_back({"agents.tau", std::move(what)}); };
  if (!(std::isfinite(tau) && tau > 0.0)) return fail("must be a positive number");
  const double leaps = problem.time.horizon / tau;
  if (!(leaps <= kMaxLeaps))
    return fail(fmt::format("gives {:.3g} tau-leap steps to time.horizon; at most 10^9 are allowed",
                            leaps));
  if (!is_multiple(problem, tau, problem.time.output_step))
    return fail(not_a_multiple("time.output_step", problem.time.output_step, tau));
  if (!is_multiple(problem, tau, agents.control_step))
    return fail(not_a_multiple("agents.control_step", agents.control_step, tau));
  const double slots = TransitBuckets::slots_needed(flat_delays(problem), tau);
  if (!(slots <= kMaxBucketSlots))
    fail(
        fmt::format("the transit buckets would need {:.3g} slots (one per pair and leap of "
                    "delay); at most 10^8 are allowed: use a larger tau",
                    slots));
}

SimulationResult simulate_tau_leap(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                   const SimulationOptions& options) {
  agents_detail::RunSetup run = agents_detail::set_up_run(problem, agents, AgentMethod::kTauLeap);
  return with_tau_leap_engine(
      problem, run.initial, agents_detail::initial_lambdas(run.rates), agents.tau, agents.scheme,
      engine, [&](auto& simulator) {
        agents_detail::start_in_transit(simulator, flat_delays(problem), run.in_transit,
                                        flat_initial_arrival(problem), engine);
        SimulationResult result = run_on_grid(simulator, problem, agents, run.rates, options);
        result.events = simulator.agent_events();  // the driver counted leaps
        result.leaps = simulator.steps();
        return result;
      });
}

SimulationResult simulate_agents(const Problem& problem, const AgentSpec& agents, Engine& engine,
                                 const SimulationOptions& options) {
  return agents.method == AgentMethod::kTauLeap
             ? simulate_tau_leap(problem, agents, engine, options)
             : simulate_exact(problem, agents, engine, options);
}

}  // namespace popsim
