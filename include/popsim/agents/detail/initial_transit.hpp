// Puts the agents in transit at t = 0 (initial.y) into a simulator before its first event. The
// agents heading to strategy i share the moves into it (transit_origins; with an arrival time,
// arrival_origins: the moves that reach that far) by the largest remainder of equal shares
// (initial_counts: the earlier origin gets the extra agent); each move's agents have the
// renewal residual of its law left (model/transit_residual.hpp), or all arrive at the given
// time (initial.y_arrival). The exact and the per-agent simulators take every agent's arrival
// time (sorted: a fixed delay's FIFO must receive them in time order); the tau-leap simulator
// takes a count per move and splits it over its slots itself, or puts it in the slot of the
// given time.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/transit_residual.hpp"

namespace popsim::agents_detail {

// `count` arrival times of agents on the move from -> to at t = 0, in increasing order.
inline std::vector<double> initial_arrival_times(const Delays& delays, Index from, Index to,
                                                 Count count, Engine& rng) {
  const TransitResidual residual(delays.law_of(from, to), delays.d(from, to));
  std::vector<double> times(static_cast<std::size_t>(count));
  for (double& t : times) t = residual.sample(rng);
  std::sort(times.begin(), times.end());
  return times;
}

// delays: the flat ones (flat_delays); in_transit: the flat counts to each strategy; arrival:
// their flat arrival times (flat_initial_arrival: 0 for the renewal residual).
template <class Simulator>
void start_in_transit(Simulator& sim, const Delays& delays, const CountVector& in_transit,
                      const Vector& arrival, Engine& rng) {
  for (Index i = 0; i < in_transit.size(); ++i) {
    if (in_transit[i] == 0) continue;
    const double at = arrival[i];
    const std::vector<Index> origins =
        at > 0.0 ? arrival_origins(delays, i, at) : transit_origins(delays, i);
    const auto m = static_cast<Index>(origins.size());
    const CountVector split = initial_counts(Vector::Ones(m), in_transit[i]);
    for (Index k = 0; k < m; ++k) {
      const Index j = origins[static_cast<std::size_t>(k)];
      if (split[k] == 0) continue;
      if constexpr (requires { sim.start_arriving(j, i, split[k], at); }) {  // tau-leap's slots
        if (at > 0.0)
          sim.start_arriving(j, i, split[k], at);
        else
          sim.start_in_transit(j, i, split[k]);
      } else if constexpr (requires { sim.start_in_transit(j, i, split[k]); }) {
        // Counted stages: each agent in a stage of its own; they hold no arrival times, and
        // transit_store_for takes the calendar when some are given (counted_stages_fit).
        if (at > 0.0)
          throw std::logic_error("counted stages cannot hold agents arriving at given times");
        sim.start_in_transit(j, i, split[k]);
      } else {
        sim.start_in_transit(j, i,
                             at > 0.0 ? std::vector<double>(static_cast<std::size_t>(split[k]), at)
                                      : initial_arrival_times(delays, j, i, split[k], rng));
      }
    }
  }
}

}  // namespace popsim::agents_detail
