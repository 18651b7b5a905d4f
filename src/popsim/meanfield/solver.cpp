#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/core/error.hpp"
#include "popsim/meanfield/detail/kernel.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim {
namespace {

void check_input(const Game& game, const Delays& delays, const Vector& x0,
                 const MeanfieldOptions& options) {
  const Index n = game.size();
  if (x0.size() != n)
    throw InputError(InputLocation{"", 0, "initial.x"},
                     fmt::format("has {} entries, the game has {} strategies", x0.size(), n));
  if (!x0.allFinite() || (x0.array() < 0.0).any())
    throw InputError(InputLocation{"", 0, "initial.x"}, "entries must be finite and >= 0");
  if (delays.size() != n || delays.d.cols() != n)
    throw InputError(InputLocation{"", 0, "delays"},
                     fmt::format("the delay matrix must be {} x {}", n, n));
  if (!delays.d.allFinite() || (delays.d.array() < 0.0).any())
    throw InputError(InputLocation{"", 0, "delays"}, "delays must be finite and >= 0");
  if (options.breakpoint_order < 1 || options.breakpoint_order > 4)
    throw InputError(InputLocation{"", 0, "meanfield.breakpoint_order"}, "allowed: 1 to 4");
  // Steps never exceed the smallest positive delay: refuse what would run for hours.
  const double step = std::min(options.step, TransitPairs(delays).min_delay());
  // The solver's rounding tolerances are absolute: below this, steps stop advancing time (a
  // denormal step hung it; the loader reports the same limit against the file's line).
  constexpr double kMinStep = 1e-9;
  if (step < kMinStep)
    throw InputError(InputLocation{"", 0, step < options.step ? "delays" : "meanfield.step"},
                     fmt::format("the step (or the smallest positive delay) is {}; at least "
                                 "1e-9 is needed",
                                 step));
  constexpr double kMaxSteps = 1e9;
  if (options.horizon / step > kMaxSteps)
    throw InputError(
        InputLocation{"", 0, step < options.step ? "delays" : "meanfield.step"},
        fmt::format("a horizon of {} at steps of {} (the step, or the smallest positive delay, "
                    "whichever is smaller) needs more than {:g} steps",
                    options.horizon, step, kMaxSteps));
}

}  // namespace

MeanfieldStats integrate_meanfield(const Game& game, const Protocol& protocol, const Delays& delays,
                                   const Vector& x0, RatePolicy& policy,
                                   const MeanfieldOptions& options, SampleSink observer) {
  check_input(game, delays, x0, options);
  const meanfield_detail::KernelSetup setup(protocol, delays, options);
  // The one runtime dispatch: from here on the game and protocol types are static.
  return std::visit(
      [&](const auto& g, const auto& p) {
        using GameT = std::decay_t<decltype(g)>;
        using ProtocolT = std::decay_t<decltype(p)>;
        meanfield_detail::Kernel<GameT, ProtocolT> kernel(g, p, setup, x0, policy, options,
                                                          observer);
        return kernel.run();
      },
      game.model(), protocol.model());
}

MeanfieldOptions meanfield_options(const Scenario& scenario) {
  MeanfieldOptions options;
  options.horizon = scenario.time.horizon;
  options.output_step = scenario.time.output_step;
  options.step = scenario.meanfield.step;
  return options;
}

MeanfieldResult solve_meanfield(const Scenario& scenario) {
  return solve_meanfield(scenario, meanfield_options(scenario));
}

MeanfieldResult solve_meanfield(const Scenario& scenario, const MeanfieldOptions& options) {
  RatePolicy policy = make_rate_policy(scenario);
  MeanfieldResult result;
  result.path = Trajectory(scenario.strategies());
  result.path.reserve(static_cast<Index>(options.horizon / options.output_step) + 2);
  auto record = [&](const MeanfieldSample& s) { result.path.append(s.t, s.x, s.y_to, s.lambda); };
  result.stats = integrate_meanfield(scenario.game, scenario.protocol, scenario.delays, scenario.x0,
                                     policy, options, record);
  result.steps = result.stats.steps;
  result.lambda_updates = policy.updates();
  return result;
}

}  // namespace popsim
