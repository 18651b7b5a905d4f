#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/interrupt.hpp"
#include "popsim/core/parameters.hpp"
#include "popsim/meanfield/detail/kernel.hpp"
#include "popsim/meanfield/detail/switching.hpp"
#include "popsim/meanfield/detail/transit_quadrature.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/block_protocols.hpp"

namespace popsim {
namespace {

// The solver's rounding tolerances are absolute (64 ulps of times of order 1, about 1e-14):
// below this, steps stop advancing time (a denormal step hung it).
constexpr double kMinStep = 1e-9;
constexpr double kMaxSteps = 1e9;
// The solver keeps the departures of every step within the longest delay.
constexpr double kMaxHistorySteps = 1e7;
// A share in transit is a running sum of departures minus arrivals, so where the flows stop it
// can end a few roundings below 0 (-5e-20 seen with BNN). Such values are written as 0; anything
// more negative is left as it is, for the checks to see.
constexpr double kRoundingLevel = 1e-13;

Vector clamped_at_rounding_level(Vector y) {
  for (Index i = 0; i < y.size(); ++i)
    if (y[i] < 0.0 && y[i] >= -kRoundingLevel) y[i] = 0.0;
  return y;
}

// The limits on the work a step implies. Steps never exceed the smallest positive delay, which
// then bounds them; its violations are keyed delays.d (the scenario reader names the key that
// set the delays).
// The longest time a random law's quadrature reaches back (its cut), 0 when all are fixed.
double longest_cut(const Delays& delays) {
  double cut = 0.0;
  for (Index j = 0; j < delays.size(); ++j)
    for (Index i = 0; i < delays.size(); ++i)
      if (i != j && delays.allowed(j, i) && delays.d(j, i) > 0.0 && !delays.law_of(j, i).is_fixed())
        cut = std::max(cut, meanfield_detail::transit_cut(delays.law_of(j, i), delays.d(j, i)));
  return cut;
}

void check_steps(double requested, const Delays& delays, double horizon, Violations& out) {
  // Before the quadrature is built: its nodes are about cut / step per pair.
  if (const double cut = longest_cut(delays); cut / requested > kMaxHistorySteps) {
    out.push_back({"delays.law", fmt::format("a transit-time law reaches {:.3g} (its 1 - 1e-9 "
                                             "quantile), {:.3g} mean-field steps of {}: at most "
                                             "10^7 are allowed (lengthen meanfield.step)",
                                             cut, cut / requested, requested)});
    return;
  }
  const TransitPairs pairs(delays, TransitPlan{requested, true});
  const double step = std::min(requested, pairs.max_step());
  const double steps = horizon / step;
  const std::size_t before = out.size();
  if (step < requested) {
    const std::string what =
        fmt::format("the shortest positive delay {} bounds the mean-field step", step);
    if (step < kMinStep)
      out.push_back(
          {"delays.d", what + "; it must be at least 1e-9 (a delay of 0 means no transit)"});
    else if (steps > kMaxSteps)
      out.push_back({"delays.d", fmt::format("{} and gives {:.3g} steps to time.horizon; at most "
                                             "10^9 are allowed (a delay of 0 means no transit)",
                                             what, steps)});
  } else if (step < kMinStep) {
    out.push_back({"meanfield.step",
                   fmt::format("must be at least 1e-9, got {} (the solver's rounding tolerances "
                               "are absolute: measure time in longer units)",
                               step)});
  } else if (steps > kMaxSteps) {
    out.push_back(
        {"meanfield.step",
         fmt::format("gives {:.3g} steps to time.horizon; at most 10^9 are allowed", steps)});
  }
  if (out.size() > before) return;
  const double spanned = pairs.longest_lag() / step;
  if (spanned > kMaxHistorySteps)
    out.push_back({"delays.d", fmt::format("the longest delay {} spans {:.3g} mean-field steps of "
                                           "{}: the solver would keep that many steps of history, "
                                           "at most 10^7 are allowed (shorten the delays or "
                                           "lengthen meanfield.step)",
                                           pairs.longest_lag(), spanned, step)});
}

// The arguments of integrate_meanfield, checked as cheaply as they can be: the guard for callers
// that did not run check_problem_structure and check_meanfield first.
void check_input(const Game& game, const Delays& delays, const Vector& x0,
                 const MeanfieldOptions& options) {
  const Index n = game.size();
  if (x0.size() != n)
    throw InputError(InputLocation{"", 0, "initial.x"},
                     fmt::format("has {} entries, the game has {} strategies", x0.size(), n));
  if (!x0.allFinite() || (x0.array() < 0.0).any())
    throw InputError(InputLocation{"", 0, "initial.x"}, "entries must be finite and >= 0");
  if (delays.size() != n || delays.d.cols() != n)
    throw InputError(InputLocation{"", 0, "delays.d"},
                     fmt::format("the delay matrix must be {} x {}", n, n));
  if (!delays.d.allFinite() || (delays.d.array() < 0.0).any())
    throw InputError(InputLocation{"", 0, "delays.d"}, "delays must be finite and >= 0");
  if (options.breakpoint_order < 1 || options.breakpoint_order > 4)
    throw InputError(InputLocation{"", 0, "meanfield.breakpoint_order"}, "allowed: 1 to 4");
  if (!(options.step > 0.0))
    throw InputError(InputLocation{"", 0, "meanfield.step"}, "must be a positive number");
  Violations steps;
  check_steps(options.step, delays, options.horizon, steps);
  throw_first(steps);
}

}  // namespace

MeanfieldStats integrate_meanfield(const Problem& problem, RateControl& rates,
                                   const MeanfieldOptions& options, SampleSink observer,
                                   const TransitHistory* before) {
  const Game game = flat_game(problem);
  const Delays delays = flat_delays(problem);
  const Vector x0 = flat_initial_state(problem);
  for (int q = 0; q < problem.population_count(); ++q) {
    const Vector& y = problem.populations[static_cast<std::size_t>(q)].y0;
    if (y.size() != 0 &&
        (y.size() != problem.size_of(q) || !y.allFinite() || (y.array() < 0.0).any()))
      throw InputError(InputLocation{"", 0, population_prefix(problem, q) + "initial.y"},
                       "needs one finite share >= 0 per strategy");
    const Vector& t = problem.populations[static_cast<std::size_t>(q)].y_arrival;
    if (t.size() != 0 && (y.size() != t.size() || !t.allFinite() || (t.array() < 0.0).any()))
      throw InputError(InputLocation{"", 0, population_prefix(problem, q) + "initial.y_arrival"},
                       "needs one finite time >= 0 per strategy, with initial.y");
  }
  const Vector y0 = flat_initial_transit(problem);
  const Vector y_arrival = flat_initial_arrival(problem);
  check_input(game, delays, x0, options);
  // The one runtime dispatch: from here on the game and protocol types are static. Several
  // populations run their protocols block by block (BlockProtocols).
  if (problem.population_count() == 1) {
    const Protocol& protocol = problem.populations.front().protocol;
    const meanfield_detail::KernelSetup setup(switching_functions(protocol, game.size()), delays,
                                              problem.layout(), options);
    return std::visit(
        [&](const auto& g, const auto& p) {
          using GameT = std::decay_t<decltype(g)>;
          using ProtocolT = std::decay_t<decltype(p)>;
          // The paper's case (a 3-strategy matrix game under Smith) with its size fixed.
          if constexpr (std::is_same_v<GameT, LinearGame> && std::is_same_v<ProtocolT, Smith>)
            if (game.size() == 3) {
              meanfield_detail::Kernel<GameT, ProtocolT, 3> kernel(g, p, setup, x0, rates, options,
                                                                   observer, before, y0, y_arrival);
              return kernel.run();
            }
          meanfield_detail::Kernel<GameT, ProtocolT> kernel(g, p, setup, x0, rates, options,
                                                            observer, before, y0, y_arrival);
          return kernel.run();
        },
        game.model(), protocol.model());
  }
  std::vector<Protocol> protocols;
  for (const Population& population : problem.populations) protocols.push_back(population.protocol);
  const BlockProtocols blocks(problem.layout(), std::move(protocols));
  const meanfield_detail::KernelSetup setup(blocks.switching_functions(), delays, problem.layout(),
                                            options);
  return std::visit(
      [&](const auto& g) {
        meanfield_detail::Kernel<std::decay_t<decltype(g)>, BlockProtocols> kernel(
            g, blocks, setup, x0, rates, options, observer, before, y0, y_arrival);
        return kernel.run();
      },
      game.model());
}

MeanfieldOptions meanfield_options(const Problem& problem, const MeanfieldSpec& spec) {
  MeanfieldOptions options;
  options.horizon = problem.time.horizon;
  options.output_step = problem.time.output_step;
  options.step = spec.step;
  return options;
}

void check_meanfield(const Problem& problem, const MeanfieldSpec& spec, Violations& out) {
  const std::size_t before = out.size();
  RangeCheck("meanfield", out).positive("step", spec.step);
  if (out.size() > before) return;
  if (spec.step > problem.time.output_step)
    out.push_back({"meanfield.step", "must not exceed time.output_step"});
  check_steps(spec.step, flat_delays(problem), problem.time.horizon, out);
}

MeanfieldResult solve_meanfield(const Problem& problem, const MeanfieldSpec& spec) {
  Violations problems;
  check_problem_structure(problem, problems);
  check_meanfield(problem, spec, problems);
  throw_first(problems);
  return solve_meanfield(problem, meanfield_options(problem, spec));
}

MeanfieldResult solve_meanfield(const Problem& problem, const MeanfieldOptions& options) {
  RateControl rates(problem);
  MeanfieldResult result;
  result.path = Trajectory(problem.strategies(), problem.population_count());
  result.path.reserve(static_cast<Index>(options.horizon / options.output_step) + 2);
  // A stop request (SIGINT, or Ctrl-C in the Python module) ends a long solve at the next
  // output time: Interrupted, nothing returned.
  auto record = [&](const MeanfieldSample& s) {
    throw_if_stop_requested();
    result.path.append(s.t, s.x, clamped_at_rounding_level(s.y_to), s.lambda.data());
  };
  result.stats = integrate_meanfield(problem, rates, options, record);
  result.steps = result.stats.steps;
  for (int q = 0; q < problem.population_count(); ++q)
    result.rate_updates.push_back(rates.updates(q));
  result.lambda_updates = result.rate_updates.front();
  result.rate_work = rates.work();
  return result;
}

}  // namespace popsim
