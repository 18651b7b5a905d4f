#include <cmath>

#include "popsim/model/rate/schedule_policies.hpp"

namespace popsim {

double PowerSchedule::at(Time t) const {
  return lambda0 / std::pow(1.0 + t / tau, power);
}

bool PowerSchedule::observe(const Observation& obs, double& lambda) {
  const double wanted = at(obs.t);
  if (!(std::abs(wanted - lambda) > resolution * lambda)) return false;
  lambda = wanted;
  return true;
}

bool RateTable::observe(const Observation& obs, double& lambda) {
  const double before = lambda;
  // Several rows may fall between two observations: the last one due wins.
  while (next < rows.size() && reached(obs.t, rows[next].first)) lambda = rows[next++].second;
  return lambda != before;
}

}  // namespace popsim
