// Feedback policies that watch the state and only ever lower lambda when it is not
// making progress (step-down) or raise and lower it to keep travel small (transit-target).
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

// step-down: at the first observation at or after t_check + period (period default 2 d_max,
// t_check = 0 at the start), S = S_bar(x, p) is compared with S_ref, its value at the previous
// check (at t = 0: the first observation). Unless S <= factor * S_ref, lambda = max(gamma lambda,
// lambda_min). Then S_ref = S, t_check = t. S_bar is Smith's storage function
// 1/2 sum_ij x_i rho [p_j - p_i]_+^2 with the protocol's rho for Smith, rho = 1 otherwise: it
// vanishes exactly where every strategy in use is a best response (the Nash equilibria of the
// simplex), so it measures the distance from equilibrium for every protocol, and needs no
// equilibrium to be known. S <= 1e-12 S_0 (S_0 the first observation's value: the equilibrium
// reached up to rounding) never counts as a failure.
struct StepDown {
  double lambda0 = 1.0;
  double gamma = 0.5;
  double factor = 0.95;
  double period = 0.0;  // > 0
  double lambda_min = 0.0;
  double rho = 1.0;  // the storage function's scale

  Time t_check = 0.0;
  double S_ref = -1.0;  // < 0: not measured yet
  double S_0 = 0.0;

  double initial_lambda() const { return lambda0; }
  bool observe(const Observation& obs, double& lambda);
};

// transit-target: the target share target(t) = target / (1 + t / target_tau)^target_power.
// At the first observation at or after t_change + period (period default d_max: the transit
// share needs that long to answer a change): when in_transit > target(t), lambda =
// max(gamma lambda, lambda_min); when in_transit < target(t) / 2 and lambda < lambda0,
// lambda = min(up lambda, lambda0); otherwise nothing. t_change is the time of the last change.
// Near an equilibrium transit vanishes with the switching, so lambda creeps back up until the
// shrinking target bites: a slowly falling lambda that follows the state.
struct TransitTarget {
  double lambda0 = 1.0;
  double target = 0.01;
  double target_tau = 100.0;
  double target_power = 1.0;
  double gamma = 0.5;
  double up = 1.1;
  double period = 0.0;  // > 0
  double lambda_min = 0.0;

  Time t_change = 0.0;

  double initial_lambda() const { return lambda0; }
  double target_at(Time t) const;
  bool observe(const Observation& obs, double& lambda);
};

}  // namespace popsim
