// Algorithm 1 with its constant M measured on the trajectory instead of bounded.
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

// The update of the paper's Algorithm 1 at an instant where it is due (t >= t_k + 2 d_max):
// with f = M (B ||V_bar|| + ||grad S_bar||) and descent = grad S_bar . V_bar, if f > 0,
// descent < 0 and descent + lambda f / (1 - delta) >= 0, sets lambda = -descent / (2 f) and
// returns true. Shared by Algorithm1 and MeasuredAlgorithm1.
bool algorithm1_rule(const Observation& obs, double M, double B, double rho, double delta,
                     double& lambda);

// The paper's Algorithm 1 (same update rule, same two conditions, same 2 d_max spacing) with
// M estimated from the observations. Lemma 1 bounds ||y'(t)|| <= M lambda^2 for t >= d_max after
// a change of lambda; the paper's M is a worst case over the whole state space and makes the
// first update cut lambda by orders of magnitude. Here
//   M_hat = safety * max over measurement windows of |Y(t_b) - Y(t_a)| / ((t_b - t_a) lambda^2),
// Y the total transit share (the only transit quantity a policy observes), a window being
// `window` time units of observations (default d_max) that all lie at least d_max after the
// last change of lambda, so that every agent in transit left at the current rate. |Y'| <=
// sqrt(n (n - 1)) ||y'||_2, so the measurement is a lower bound of what Lemma 1 bounds; the
// running max and the safety factor (default 2) make up for that. No update happens before the
// first window completes (M_hat undefined) nor while M_hat = 0.
struct MeasuredAlgorithm1 {
  double lambda0 = 1.0;
  double delta = 0.25;
  double B = 0.0;
  double rho = 0.25;
  double d_max = 0.0;
  double safety = 2.0;
  double window = 0.0;  // > 0

  Time t_last = 0.0;         // time of the last change of lambda
  double M_hat = 0.0;        // safety * running max so far; 0 while nothing was measured
  Time window_start = -1.0;  // < 0: no window open
  double transit_at_start = 0.0;

  double initial_lambda() const { return lambda0; }
  bool observe(const Observation& obs, double& lambda);

 private:
  void measure(const Observation& obs, double lambda);
};

}  // namespace popsim
