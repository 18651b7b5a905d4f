// Open-loop rate schedules: lambda is a function of time only.
#pragma once

#include <utility>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/rate/observation.hpp"

namespace popsim {

// schedule: lambda(t) = lambda0 / (1 + t / tau)^power. Rates only change at observations (and
// every change is a breakpoint of the mean field), so the rate in force is replaced by lambda(t)
// at the first observation where |lambda(t) - lambda| > resolution * lambda: a staircase within
// a relative `resolution` (default 1%) of the curve.
struct PowerSchedule {
  double lambda0 = 1.0;
  double tau = 10.0;
  double power = 1.0;
  double resolution = 0.01;

  double initial_lambda() const { return lambda0; }
  double at(Time t) const;
  bool observe(const Observation& obs, double& lambda);
};

// table: piecewise constant, rows (t_k, lambda_k) with t_0 = 0 and increasing times; lambda_k
// is in force from the first observation at or after t_k.
struct RateTable {
  std::vector<std::pair<Time, double>> rows;  // non-empty

  std::size_t next = 1;  // the first row not yet applied

  double initial_lambda() const { return rows.front().second; }
  bool observe(const Observation& obs, double& lambda);
};

}  // namespace popsim
