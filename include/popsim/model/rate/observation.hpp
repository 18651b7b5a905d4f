// What a rate policy sees at each observation, and the rule every policy follows: lambda only
// changes inside observe(), and is constant between observations.
#pragma once

#include "popsim/core/types.hpp"

namespace popsim {

// What a policy may look at: the in-game shares x (of the whole population), the payoffs
// p = F(x), and the share of the population in transit.
struct Observation {
  Time t;
  const Vector& x;
  const Vector& p;
  double in_transit;
};

struct RateUpdate {
  Time t;
  double lambda;
};

// True when t has reached `due`, up to a few ulps: t comes from an integer step counter, `due`
// from sums that may not land on it exactly.
inline bool reached(Time t, Time due) {
  return t >= due - 1e-12 * (1.0 + (t < 0 ? -t : t));
}

}  // namespace popsim
