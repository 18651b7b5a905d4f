// The mean-field delay differential equation in flux form:
//   phi_ji(s) = lambda(s) x_j(s) rho_ji(F(x(s)))  for s >= 0, 0 before,
//   x_i'(t)   = sum_j phi_ji(t - d_ji) - sum_j phi_ij(t),
//   y_ji(t)   = integral_{t - d_ji}^{t} phi_ji(s) ds,
// with the rate policy in the loop: it observes the state after every step, and an arrival
// carries the rate that was in force at its departure.
//
// Method: classical Runge-Kutta 4 by the method of steps. Departures are integrated with the
// stage fluxes; each step's departed mass goes into a history with a quartic rate profile
// (detail/history.hpp), and arrivals are read from it (rates at the stages, exact masses for the
// update), so sum x + sum y is conserved to rounding error and y is a sum of non-negative
// masses. The x dense output is the cubic Hermite interpolant. Steps land on the grid k * h, on
// the output times, on the breakpoints (sums of up to `breakpoint_order` delays after t = 0
// and after every rate change), and on the kinks of the protocol (sign changes of p_j - p_i,
// located by root finding on the dense output) and their delayed echoes. Steps never exceed the
// smallest positive delay, so every arrival reads a completed step.
#pragma once

#include <type_traits>
#include <utility>
#include <vector>

#include "popsim/analysis/rate_control.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/trajectory.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim {

struct MeanfieldOptions {
  Time horizon = 30.0;
  double step = 0.01;        // the step grid; smaller where breakpoints or kinks fall
  double output_step = 0.1;  // samples at t = m * output_step, m = 0, 1, ..., <= horizon
  bool locate_kinks = true;  // land steps on sign changes of the protocol's brackets
  int breakpoint_order = 3;  // derivative order up to which discontinuities are tracked (1-4)
  // Exponential and Erlang transit times as chains of stages (exact: an ODE); false treats
  // them by quadrature like the other random laws (for comparison).
  bool chain_trick = true;
};

// One sample on the output grid. y_to(i) is the share in transit to i.
struct MeanfieldSample {
  Time t;
  const Vector& x;
  const Vector& y_to;
  const std::vector<double>& lambda;  // per population
};

struct MeanfieldStats {
  long steps = 0;     // accepted steps
  long rejected = 0;  // steps redone shorter to land on a kink
  long kinks = 0;     // kinks landed on
};

// A non-owning reference to an observer called once per output time (not a hot path).
class SampleSink {
 public:
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, SampleSink>>>
  SampleSink(F& f)  // NOLINT(google-explicit-constructor): a reference wrapper
      : object_(&f), call_([](void* o, const MeanfieldSample& s) { (*static_cast<F*>(o))(s); }) {}
  void operator()(const MeanfieldSample& s) const { call_(object_, s); }

 private:
  void* object_;
  void (*call_)(void*, const MeanfieldSample&);
};

// The solver proper: problem (its game, every population's protocol, delays and initial state on
// the flat state of all populations), rates (the policies in the loop), algorithm (options),
// and an observer. Throws InputError for inconsistent input and RuntimeFailure when the payoff
// map produces a non-finite value (naming time and state).
// `before`: departures before t = 0 still in transit at 0 (the initial function of the delay
// equation; none when null), so that a run can continue another from its state and history.
// The problem's initial state is then the in-game part only.
MeanfieldStats integrate_meanfield(const Problem& problem, RateControl& rates,
                                   const MeanfieldOptions& options, SampleSink observer,
                                   const TransitHistory* before = nullptr);

template <class Observer>
MeanfieldStats integrate_meanfield(const Problem& problem, RateControl& rates,
                                   const MeanfieldOptions& options, Observer&& observer,
                                   const TransitHistory* before = nullptr) {
  return integrate_meanfield(problem, rates, options, SampleSink(observer), before);
}

struct MeanfieldResult {
  Trajectory path;
  std::vector<RateUpdate> lambda_updates;  // of the first population; starts with [0, lambda_0]
  std::vector<std::vector<RateUpdate>> rate_updates;  // of every population
  long steps = 0;
  MeanfieldStats stats;
  RuleWork rate_work;  // the rate policies' own computation (the predictive policy's)
};

// The solver's setting a user chooses (a scenario's [meanfield] section).
struct MeanfieldSpec {
  double step = 0.01;  // the step grid; never more than the shortest positive delay
};

// The options for a problem's output grid with this step.
MeanfieldOptions meanfield_options(const Problem& problem, const MeanfieldSpec& spec);

// What the solver refuses for this problem, keyed as in scenario files: a step that is not
// positive or exceeds time.output_step, fewer than 1e-9 or more than 10^9 steps to the horizon
// (the step or the shortest positive delay, whichever is smaller), more than 10^7 steps of
// history (the longest delay over the step).
void check_meanfield(const Problem& problem, const MeanfieldSpec& spec, Violations& out);

// The problem's mean field on its output grid, with the policy of its rate spec. Throws
// InputError for what check_problem_structure and check_meanfield report, and Interrupted at
// the first output time after a stop request (core/interrupt.hpp).
MeanfieldResult solve_meanfield(const Problem& problem, const MeanfieldSpec& spec);
MeanfieldResult solve_meanfield(const Problem& problem, const MeanfieldOptions& options);

}  // namespace popsim
