#include <algorithm>
#include <cmath>

#include "popsim/model/rate/heuristic_policies.hpp"
#include "popsim/model/storage.hpp"

namespace popsim {

bool StepDown::observe(const Observation& obs, double& lambda) {
  if (S_ref < 0.0) {  // the first observation sets the reference
    S_ref = observed_storage(obs, rho);
    S_0 = S_ref;
    t_check = obs.t;
    return false;
  }
  if (!reached(obs.t, t_check + period)) return false;
  const double S = observed_storage(obs, rho);
  const bool progress = S <= factor * S_ref || S <= 1e-12 * S_0;
  S_ref = S;
  t_check = obs.t;
  if (progress || lambda <= lambda_min) return false;
  lambda = std::max(gamma * lambda, lambda_min);
  return true;
}

double TransitTarget::target_at(Time t) const {
  return target / std::pow(1.0 + t / target_tau, target_power);
}

bool TransitTarget::observe(const Observation& obs, double& lambda) {
  if (!reached(obs.t, t_change + period)) return false;
  const double goal = target_at(obs.t);
  double next = lambda;
  if (obs.in_transit > goal)
    next = std::max(gamma * lambda, lambda_min);
  else if (obs.in_transit < 0.5 * goal)
    next = std::min(up * lambda, lambda0);
  if (next == lambda) return false;
  lambda = next;
  t_change = obs.t;
  return true;
}

}  // namespace popsim
