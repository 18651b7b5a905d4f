#include <cmath>

#include "popsim/model/rate/measured_algorithm1.hpp"

namespace popsim {

void MeasuredAlgorithm1::measure(const Observation& obs, double lambda) {
  // Lemma 1 holds from d_max after a change of lambda on: only then does every agent in
  // transit carry the current rate.
  if (!reached(obs.t, t_last + d_max)) return;
  if (window_start < 0.0) {
    window_start = obs.t;
    transit_at_start = obs.in_transit;
    return;
  }
  const double span = obs.t - window_start;
  if (!reached(obs.t, window_start + window) || !(span > 0.0)) return;
  const double slope = std::abs(obs.in_transit - transit_at_start) / span;
  M_hat = std::max(M_hat, safety * slope / (lambda * lambda));
  window_start = obs.t;
  transit_at_start = obs.in_transit;
}

bool MeasuredAlgorithm1::observe(const Observation& obs, double& lambda) {
  measure(obs, lambda);
  if (!reached(obs.t, t_last + 2.0 * d_max) || !(M_hat > 0.0)) return false;
  if (!algorithm1_rule(obs, M_hat, B, rho, delta, lambda)) return false;
  t_last = obs.t;
  window_start = -1.0;  // the next window opens d_max after this change
  return true;
}

}  // namespace popsim
