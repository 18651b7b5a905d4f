#include <fmt/format.h>

#include <cmath>
#include <string>

#include "popsim/agents/detail/driver.hpp"
#include "popsim/agents/detail/tau_leap_engine.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/core/error.hpp"

namespace popsim {

namespace {

constexpr double kMaxLeaps = 1e9;        // as the scenario loader allows
constexpr double kMaxBucketSlots = 1e8;  // 800 MB of counts
// How far from a whole number step / tau may be (rounding of decimal inputs only).
constexpr double kMultipleTolerance = 1e-9;

void require(bool ok, const Scenario& scenario, const std::string& what) {
  if (!ok) throw InputError(InputLocation{scenario.source, 0, "agents.tau"}, what);
}

// step = r tau with r a whole number >= 1, and the grid of step drifts from the grid of tau by
// less than a hundredth of a leap up to the horizon.
void require_multiple(const Scenario& scenario, const char* key, double step) {
  const double tau = scenario.agents.tau;
  const double ratio = step / tau;
  const double whole = std::round(ratio);
  const double gap = std::abs(ratio - whole);
  const double points = scenario.time.horizon / step;
  require(
      whole >= 1.0 && gap <= kMultipleTolerance * whole && gap * points <= 0.01, scenario,
      fmt::format("{} = {} must be a whole multiple of agents.tau = {} (within 1e-9 "
                  "relative), so that every row and control time ends a leap; {} / {} = {:.12g}",
                  key, step, tau, step, tau, ratio));
}

}  // namespace

void check_tau_leap_inputs(const Scenario& scenario) {
  const double tau = scenario.agents.tau;
  require(std::isfinite(tau) && tau > 0.0, scenario, "must be a positive number");
  const double leaps = scenario.time.horizon / tau;
  require(
      leaps <= kMaxLeaps, scenario,
      fmt::format("gives {:.3g} tau-leap steps to time.horizon; at most 10^9 are allowed", leaps));
  require_multiple(scenario, "time.output_step", scenario.time.output_step);
  require_multiple(scenario, "agents.control_step", scenario.agents.control_step);
  const double slots = TransitBuckets::slots_needed(scenario.delays, tau);
  require(slots <= kMaxBucketSlots, scenario,
          fmt::format("the transit buckets would need {:.3g} slots (one per pair and leap of "
                      "delay); at most 10^8 are allowed: use a larger tau",
                      slots));
}

SimulationResult simulate_tau_leap(const Scenario& scenario, Engine& engine,
                                   const SimulationOptions& options, TauLeapScheme scheme) {
  check_simulation_inputs(scenario);
  check_tau_leap_inputs(scenario);
  RatePolicy policy = make_rate_policy(scenario);
  const CountVector initial = initial_counts(scenario.x0, scenario.agents.N);
  return with_tau_leap_engine(
      scenario, initial, policy.lambda(), scheme, engine, [&](auto& simulator) {
        SimulationResult result = run_on_grid(simulator, scenario, policy, options);
        result.events = simulator.agent_events();  // the driver counted leaps
        return result;
      });
}

void check_agent_inputs(const Scenario& scenario) {
  const std::string& method = scenario.agents.method;
  if (method != "exact" && method != "tau-leap")
    throw InputError(InputLocation{scenario.source, 0, "agents.method"},
                     "unknown method '" + method + "' (allowed: exact, tau-leap)");
  check_simulation_inputs(scenario);
  if (method == "tau-leap") check_tau_leap_inputs(scenario);
}

SimulationResult simulate_agents(const Scenario& scenario, Engine& engine,
                                 const SimulationOptions& options) {
  check_agent_inputs(scenario);
  return scenario.agents.method == "tau-leap" ? simulate_tau_leap(scenario, engine, options)
                                              : simulate_exact(scenario, engine, options);
}

}  // namespace popsim
