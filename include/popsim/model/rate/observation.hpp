// What a rate policy sees at each observation, and the rule every policy follows: lambda only
// changes inside observe(), and is constant between observations.
#pragma once

#include "popsim/core/types.hpp"
#include "popsim/model/population.hpp"

namespace popsim {

// What a policy may look at: the in-game shares x of its population, the payoffs p = F(x) of
// its strategies, and the share of its population in transit (analysis/rate_control.hpp says
// what each policy observes when there are several populations). `layout` is set when one
// policy observes several populations' blocks at once (a shared rate over a multi-population
// game): the storage function is then summed block by block (model/storage.hpp).
struct Observation {
  Time t;
  const Vector& x;
  const Vector& p;
  double in_transit;
  const Layout* layout = nullptr;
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
