// What the fuzz target does with one input, shared with the regression test that replays the
// inputs the fuzzer once crashed on (regressions_test.cpp). An input is a scenario file; its
// lines "#@set KEY=VALUE" (TOML comments, so they do not change the file) are --set overrides.
// A scenario the loader rejects must be rejected with an InputError that names where; one it
// lines "#@unset KEY" are --unset keys (applied first, as on the command line). One it
// accepts must satisfy the loader's promises (scenario.hpp, delays.hpp), must be analysable
// without exceptions, NaN or infinities where the analysis promises numbers, and, cut down to a
// tiny run (tiny() below), must give a mean field and a simulation with finite shares that
// conserve mass. Any other outcome throws InvariantViolation or lets the library's exception
// through (the fuzzer reports either as a crash, with the message).
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "popsim/agents/detail/time_grid.hpp"
#include "popsim/agents/simulate.hpp"
#include "popsim/agents/tau_leap.hpp"
#include "popsim/analysis/analysis.hpp"
#include "popsim/control/install.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/random.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/run.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim::fuzz {

struct InvariantViolation : std::logic_error {
  using std::logic_error::logic_error;
};

inline void expect(bool ok, const std::string& what) {
  if (!ok) throw InvariantViolation(what);
}

// The analysis, the mean field and a simulation are run for games this small only, so that
// every input takes milliseconds (support enumeration is exhaustive up to 10 strategies).
inline constexpr Index kMaxExercisedStrategies = 10;

// What follows `marker` on each line that starts with it.
inline std::vector<std::string_view> marked_lines(std::string_view text, std::string_view marker) {
  std::vector<std::string_view> entries;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.substr(0, marker.size()) == marker) entries.push_back(line.substr(marker.size()));
    start = end + 1;
  }
  return entries;
}

inline std::vector<Override> overrides_in(std::string_view text) {
  std::vector<Override> overrides;
  for (const std::string_view entry : marked_lines(text, "#@set ")) {
    const std::size_t equals = entry.find('=');
    if (equals != std::string_view::npos && equals > 0)
      overrides.push_back(
          {std::string(entry.substr(0, equals)), std::string(entry.substr(equals + 1))});
  }
  return overrides;
}

inline std::vector<std::string> unsets_in(std::string_view text) {
  std::vector<std::string> keys;
  for (const std::string_view entry : marked_lines(text, "#@unset ")) keys.emplace_back(entry);
  return keys;
}

inline bool finite_nonnegative(const Matrix& m) {
  return m.allFinite() && (m.array() >= 0.0).all();
}

// The loader's promises about an accepted scenario, for every population.
inline void check_loader_promises(const Scenario& s) {
  const Index n = s.strategies();
  expect(n >= 2, "accepted a game with fewer than 2 strategies");
  double masses = 0.0;
  for (int q = 0; q < s.population_count(); ++q) {
    const Population& p = s.populations[static_cast<std::size_t>(q)];
    const Index size = s.size_of(q);
    masses += p.mass;
    expect(std::isfinite(p.mass) && p.mass > 0.0, "a population of mass <= 0");
    expect(p.x0.size() == size && finite_nonnegative(p.x0), "x0 is not a finite state of the game");
    // initial.y: the agents already in transit; in game plus in transit is the whole population.
    expect(p.y0.size() == 0 || (p.y0.size() == size && finite_nonnegative(p.y0)),
           "y0 is neither empty nor finite shares of the game's strategies");
    const double in_transit = p.y0.size() == 0 ? 0.0 : p.y0.sum();
    expect(std::abs(p.x0.sum() + in_transit - 1.0) <= 1e-12, "x0 + y0 is not on the simplex");
    expect(p.delays.d.rows() == size && p.delays.d.cols() == size, "delays do not match the game");
    expect(finite_nonnegative(p.delays.d), "delays are not finite and >= 0");
    expect(p.delays.d.diagonal().isZero(0.0), "delays have a nonzero diagonal");
    expect(std::isfinite(p.protocol.scale()) && p.protocol.scale() > 0.0, "bad protocol scale");
    const RateSpec& rate = s.shared_rate ? *s.shared_rate : p.rate;
    expect(std::isfinite(initial_lambda(rate)) && initial_lambda(rate) > 0.0, "bad lambda");
    expect(std::isfinite(p.kappa) && p.kappa > 0.0, "bad kappa");
  }
  expect(std::abs(masses - 1.0) <= 1e-9, "the masses do not sum to 1");
  expect(std::isfinite(s.time.horizon) && s.time.horizon > 0.0, "bad horizon");
  expect(s.time.output_step > 0.0 && s.time.horizon / s.time.output_step <= 1e6, "bad rows");
  expect(s.meanfield.step > 0.0 && s.meanfield.step <= s.time.output_step, "bad meanfield.step");
  expect(s.agents.N >= 1 && s.agents.control_step > 0.0, "bad agents");
  expect(s.agents.method != AgentMethod::kTauLeap || s.agents.tau > 0.0, "bad tau");
  expect(s.ensemble.replicates >= 1 && s.validate.replicates >= 2, "bad replicates");
  expect(!s.name.empty() && s.name.find('/') == std::string::npos, "bad name");
}

// Each equilibrium is a state of what dist_ne measures: of the game (one population, or
// classes sharing it) on the simplex, or of the block game with population p's block summing
// to its mass.
inline void check_equilibrium(const Vector& x, const Scenario& s) {
  const bool flat = s.population_count() > 1 && s.coupling == Coupling::kBlocks;
  expect(x.allFinite() && x.size() == (flat ? s.strategies() : s.game.size()),
         "a Nash equilibrium of the wrong size or not finite");
  if (!flat) {
    expect(std::abs(x.sum() - 1.0) <= 1e-9, "a Nash equilibrium is not on the simplex");
    return;
  }
  const Layout layout = s.layout();
  for (int q = 0; q < s.population_count(); ++q) {
    const Block& b = layout.block(q);
    expect(std::abs(x.segment(b.offset, b.size).sum() -
                    s.populations[static_cast<std::size_t>(q)].mass) <= 1e-9,
           "a Nash equilibrium's block does not sum to its population's mass");
  }
}

inline void check_analysis(const ProblemAnalysis& analysis, const Scenario& s) {
  const GameAnalysis& a = analysis.game;
  expect(a.n == s.strategies(), "analysis of the wrong size");
  expect(std::isfinite(a.B) && a.B >= 0.0, "B is not a finite number >= 0");
  expect(std::isfinite(a.contractivity.eigenvalue), "contractivity eigenvalue is not finite");
  expect(a.rho_max > 0.0, "rho_max is not > 0 (it may be +inf)");  // false for NaN as well
  expect(a.rho_admissible, "the loader accepted a scale the analysis finds inadmissible");
  // M may overflow for a huge rho on a game whose payoffs never differ, unless Algorithm 1 is
  // to use it (the loader checks that case).
  expect(a.M >= 0.0 && std::isfinite(a.d_max), "M is NaN or negative, or d_max is not finite");
  for (const Population& p : s.populations) {
    const auto* paper = std::get_if<Algorithm1Spec>(s.shared_rate ? &*s.shared_rate : &p.rate);
    expect(std::isfinite(a.M) || paper == nullptr || paper->M.has_value(),
           "Algorithm 1's M overflows");
  }
  for (const Vector& x : a.nash_equilibria) check_equilibrium(x, s);
}

// What the loader's admissibility promises at a few states of X_ext: finite payoffs and switch
// probabilities in [0, 1] whose rows sum to at most 1 (up to rounding), for every population
// on its own block (its shares normalised by its mass, as the engines do).
inline void check_switch_probabilities(const Scenario& s) {
  const Index n = s.strategies();
  const Game game = flat_game(s);
  const Layout layout = s.layout();
  Vector barycenter(n);
  for (int q = 0; q < s.population_count(); ++q) {
    const Block& b = layout.block(q);
    barycenter.segment(b.offset, b.size)
        .setConstant(s.populations[static_cast<std::size_t>(q)].mass / static_cast<double>(b.size));
  }
  const Vector x0 = flat_initial_state(s);
  for (const Vector& x : {x0, Vector(0.5 * x0), barycenter}) {
    const Vector p = game.payoff(x);
    expect(p.allFinite(), "the payoffs are not finite on X_ext");
    for (int q = 0; q < s.population_count(); ++q) {
      const Block& b = layout.block(q);
      const Population& own = s.populations[static_cast<std::size_t>(q)];
      const Matrix P = own.protocol.switch_probabilities(x.segment(b.offset, b.size) / own.mass,
                                                         p.segment(b.offset, b.size));
      expect(P.allFinite() && (P.array() >= 0.0).all(), "switch probabilities not finite or < 0");
      expect(P.rowwise().sum().maxCoeff() <= 1.0 + 1e-9, "switch probabilities sum to more than 1");
    }
  }
}

// A rate spec cut down as tiny() says.
inline void tiny_rate(RateSpec& rate) {
  std::visit(
      [](auto& spec) {
        if constexpr (requires { spec.lambda; }) spec.lambda = std::min(spec.lambda, 10.0);
        if constexpr (requires { spec.lambda_min; })
          spec.lambda_min = std::min(spec.lambda_min, spec.lambda / 2.0);
      },
      rate);
}

// The scenario cut down to a run of milliseconds: horizon <= 1, at most 100 output rows and
// 1000 mean-field steps (positive delays at least one step, at most twice the horizon), at most
// 50 agents revising at a rate of at most 10 and observed at most 100 times.
inline Scenario tiny(Scenario s) {
  s.time.horizon = std::min(s.time.horizon, 1.0);
  const double horizon = s.time.horizon;
  s.time.output_step = std::clamp(s.time.output_step, horizon / 100.0, horizon);
  s.meanfield.step = std::clamp(s.meanfield.step, horizon / 1000.0, s.time.output_step);
  const double step = s.meanfield.step;
  for (Population& p : s.populations) {
    p.delays.d = p.delays.d.unaryExpr(
        [&](double d) { return d > 0.0 ? std::clamp(d, step, 2.0 * horizon) : 0.0; });
    tiny_rate(p.rate);
    p.kappa = std::min(p.kappa, 1.0);
  }
  if (s.shared_rate) tiny_rate(*s.shared_rate);
  s.agents.N = std::max<Count>(std::min<Count>(s.agents.N, 50), s.population_count());
  s.agents.control_step = std::max(s.agents.control_step, horizon / 100.0);
  // The clamped steps must keep a common clock (check_agents), as the loaded ones had.
  if (!common_clock(s.time.output_step, s.agents.control_step))
    s.agents.control_step = s.time.output_step;
  if (s.agents.method == AgentMethod::kTauLeap) {  // leaps must divide the output and control steps
    s.agents.control_step = s.time.output_step;
    s.agents.tau = s.time.output_step / 10.0;
  }
  return s;
}

// Every row of a path: finite shares, none below -tol, in game plus in transit summing to 1.
inline void check_path(const Trajectory& path, Index n, double tol, const std::string& what) {
  expect(path.rows() >= 1 && path.strategies() == n, what + ": no rows or the wrong width");
  for (Index r = 0; r < path.rows(); ++r) {
    const Vector x = path.x(r);
    const Vector y = path.y(r);
    expect(std::isfinite(path.time(r)) && x.allFinite() && y.allFinite() &&
               std::isfinite(path.lambda(r)),
           what + ": a value is not finite");
    expect(x.minCoeff() >= -tol && y.minCoeff() >= -tol, what + ": a negative share");
    expect(std::abs(x.sum() + y.sum() - 1.0) <= tol, what + ": mass is not conserved");
    expect(path.lambda(r) >= 0.0, what + ": a negative rate");
  }
}

inline void check_runs(const Scenario& scenario) {
  const Scenario s = tiny(scenario);
  // An explicit step too large for the rates (lambda h far beyond 1) must be reported as such,
  // never returned as a path with negative shares (a past finding of this fuzzer).
  try {
    const MeanfieldResult meanfield = solve_meanfield(s, s.meanfield);
    check_path(meanfield.path, s.strategies(), 1e-9, "mean field");
  } catch (const RuntimeFailure& e) {
    expect(std::string(e.what()).find("left the state space") != std::string::npos,
           std::string("mean field failed without saying where: ") + e.what());
  }
  Engine engine = stream(s.agents.seed, 0);
  const SimulationResult run = simulate_agents(s, s.agents, engine);  // the scenario's method
  check_path(run.path, s.strategies(), 1e-12, "simulation");
}

inline void check_rejection(const InputError& e) {
  expect(!e.reason().empty(), "an InputError without a reason");
  expect(!e.where().file.empty(), "an InputError that names no file or option");
}

// Returns true when the scenario was accepted.
inline bool exercise(std::string_view input) {
  install_control_policies();  // as the program does: rate.policy = "predictive" runs
  const std::string text(input);
  Scenario scenario;
  try {
    ScenarioDocument document = ScenarioDocument::from_text(text, "fuzz.toml");
    document.unset(unsets_in(text));
    document.set(overrides_in(text));
    scenario = document.scenario();
  } catch (const InputError& e) {
    check_rejection(e);
    return false;
  }
  check_loader_promises(scenario);
  check_switch_probabilities(scenario);
  if (scenario.strategies() > kMaxExercisedStrategies) return true;
  check_analysis(analyze(scenario), scenario);
  check_runs(scenario);
  return true;
}

}  // namespace popsim::fuzz
