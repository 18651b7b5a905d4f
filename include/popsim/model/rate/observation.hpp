// What a rate policy sees at each observation, and the rule every policy follows: lambda only
// changes inside observe(), and is constant between observations.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/population.hpp"

namespace popsim {

// The departures of the last time units before an observation that may still be in transit,
// as the engine knows them: intervals [edges[b], edges[b + 1]] (times relative to the
// observation, increasing, the last 0) and for each interval n x n matrices indexed (from j,
// to i): the departure rate j -> i at the interval's start, 1/3, 2/3 and end, and the mass that
// departed in it (shares of the population). Only pairs with a positive delay are filled. The
// mean field gives its own flux history, the agents their switches (a constant rate per
// interval), so that a policy can continue the dynamics from the state it observes
// (control/predictive.hpp).
struct TransitHistory {
  std::vector<Time> edges;
  std::vector<Matrix> start, third, two_thirds, end, mass;
  Index intervals() const { return static_cast<Index>(mass.size()); }
};

// An engine's view of its agents in transit, asked for only when a policy needs it.
class TransitView {
 public:
  virtual ~TransitView() = default;
  // The departures of at least the last `span` time units (every one still in transit).
  virtual void history(double span, TransitHistory& out) const = 0;

 protected:
  TransitView() = default;
  TransitView(const TransitView&) = default;
  TransitView& operator=(const TransitView&) = default;
};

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
  const TransitView* transit_view = nullptr;  // set by the engines for one population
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
