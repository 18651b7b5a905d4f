// Agents already on the road at t = 0 (initial.y): how much of their trip is left. They are
// taken as found under way at a random moment of a steady flow of departures: the renewal
// (equilibrium) residual, of density (1 - F(r)) / mean. A traveller found so is on a
// size-biased trip (longer trips are more often under way: density t f(t) / mean) and is
// uniformly far along it, which is how it is drawn. For a fixed delay d it is uniform on
// (0, d]; for an exponential law the law itself (memoryless); for an Erlang law of k stages
// every stage equally likely (the mean field's chains start so). It keeps every law's support:
// nobody arrives later than a trip could take.
#pragma once

#include <vector>

#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/transit_law.hpp"

namespace popsim {

class TransitResidual {
 public:
  // For a law of mean `mean` > 0.
  TransitResidual(const TransitLaw& law, double mean);
  // A remaining time in (0, longest trip].
  double sample(Engine& rng) const;

 private:
  double size_biased(Engine& rng) const;

  TransitLaw law_;
  double mean_;
  // Empirical laws: the cumulative size-biased weights of the samples or of the bins.
  std::vector<double> cumulative_;
};

// The moves into `to` that agents in transit to it at t = 0 are on: every allowed j != to with
// d(j, to) > 0, in index order; they share those agents equally (initial.y gives no origin).
std::vector<Index> transit_origins(const Delays& delays, Index to);

// The moves into `to` that agents arriving there at time `arrival` (initial.y_arrival) are on:
// those of transit_origins whose reach (Delays::reach) is at least `arrival`, so that the trip
// can take that long (and a fixed delay's first-in first-out order holds: every later departure
// on the move arrives after them). Empty when `arrival` exceeds longest_reach_into(to).
std::vector<Index> arrival_origins(const Delays& delays, Index to, double arrival);
// The largest reach among the moves of transit_origins (0 when there are none).
double longest_reach_into(const Delays& delays, Index to);

}  // namespace popsim
