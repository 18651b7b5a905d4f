#include <algorithm>
#include <cmath>
#include <string>

#include "popsim/agents/detail/time_grid.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/core/error.hpp"

namespace popsim {

namespace {

// Enough rows for any sensible run; more would only exhaust memory.
constexpr double kMaxGridPoints = 1e8;

void require(bool ok, const Scenario& scenario, const std::string& key, const std::string& what) {
  if (!ok) throw InputError(InputLocation{scenario.source, 0, key}, what);
}

void check_step(const Scenario& scenario, const std::string& key, double step) {
  require(std::isfinite(step) && step > 0.0, scenario, key, "must be a positive number");
  require(scenario.time.horizon / step < kMaxGridPoints, scenario, key,
          "gives more than 1e8 points up to time.horizon; use a larger step");
}

}  // namespace

void check_simulation_inputs(const Scenario& scenario) {
  const Index n = scenario.strategies();
  require(scenario.agents.N >= 1, scenario, "agents.N", "must be at least 1");
  require(std::isfinite(scenario.time.horizon) && scenario.time.horizon >= 0.0, scenario,
          "time.horizon", "must be a finite number >= 0");
  check_step(scenario, "time.output_step", scenario.time.output_step);
  check_step(scenario, "agents.control_step", scenario.agents.control_step);
  require(scenario.x0.size() == n, scenario, "initial.x",
          "must have one entry per strategy (" + std::to_string(n) + ")");
  require((scenario.x0.array() >= 0.0).all() && std::abs(scenario.x0.sum() - 1.0) <= 1e-9, scenario,
          "initial.x", "must be non-negative and sum to 1");
  require(std::isfinite(scenario.rate.lambda) && scenario.rate.lambda >= 0.0, scenario,
          "rate.lambda", "must be a finite number >= 0");
  require(scenario.delays.size() == n, scenario, "delays",
          "must be an n x n matrix for n = " + std::to_string(n));
  require((scenario.delays.d.array() >= 0.0).all() && scenario.delays.d.allFinite(), scenario,
          "delays", "must be finite and non-negative");
}

CountVector initial_counts(const Vector& x0, Count population) {
  const Index n = x0.size();
  CountVector counts(n);
  const double total = static_cast<double>(population);
  double cumulative = 0.0;
  Count assigned = 0;
  for (Index i = 0; i < n; ++i) {
    cumulative += x0[i];
    const Count up_to = i + 1 == n
                            ? population
                            : static_cast<Count>(std::llround(total * std::min(cumulative, 1.0)));
    counts[i] = std::max<Count>(up_to - assigned, 0);
    assigned += counts[i];
  }
  return counts;
}

}  // namespace popsim
