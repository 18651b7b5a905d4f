// The agents in transit of the tau-leap simulator: per ordered pair (j, i) with d_ji > 0, a
// ring buffer of counts, one slot per step of arrival.
//
// Timing. Step k runs from k tau to (k + 1) tau; the departures drawn in step k leave the game
// at its end, and the arrivals released in step k join at its end. Write d_ji / tau = m + f with
// m whole and 0 <= f < 1. A departure of step k stands for one anywhere in [k tau, (k + 1) tau),
// so in the model it arrives in [(k + m + f) tau, (k + m + 1 + f) tau): a share 1 - f of that
// interval lies in step k + m, a share f in step k + m + 1. So each pair's departures of a step
// are split by a Binomial(departures, f): those go to the slot of step k + m + 1, the rest to
// step k + m. An agent is then out of the game for m or m + 1 steps, m + f on average: the mean
// transit time is d_ji exactly, and the expected arrivals of step k are
// (1 - f) D_{k-m} + f D_{k-m-1}, the linear interpolation of the delayed departures (the
// cumulative arrivals are right to O(tau^2)). When f = 0 (within 1e-9 relative: 1.0 / 0.1 need
// not be 10 exactly) every agent waits exactly m steps and at a grid time the slots hold exactly
// the mean field's y_ji(t) = integral_{t - d}^{t} phi_ji. With m = 0 (0 < d < tau) the share
// 1 - f rejoins at the end of its own step. A pair needs m + 1 slots (f = 0) or m + 2 (f > 0):
// offsets 0 .. m + 1 from the current step, so memory is O(n^2 d_max / tau) counts.
//
// Random transit times T (a law that is not fixed) generalise the split: a departure of step k
// arrives in step k + m when m <= U + T / tau < m + 1, U uniform on [0, 1) (its place in the
// step), which has probability p_m = A_m - A_{m-1}, A_m the average of T's distribution function
// over [m tau, (m + 1) tau] (A_{-1} = 0). Each pair's departures of a step are split over the
// offsets by a multinomial of these p_m (conditional binomials); for a fixed delay it is the
// two-slot split above. An unbounded law is cut at its 1 - 1e-9 quantile, the mass beyond
// arriving in the last slot, so every agent arrives (counts stay exact).
#pragma once

#include <cassert>
#include <cstdint>
#include <vector>

#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class TransitBuckets {
 public:
  // One ring per pair (j, i), j != i, with d(j, i) > 0.
  TransitBuckets(const Delays& delays, double tau);

  // Slots all the rings of these delays need at this step.
  static double slots_needed(const Delays& delays, double tau);

  static constexpr int kNoPair = -1;
  // The ring of switches j -> i, or kNoPair when d(j, i) == 0 (the agent joins at once).
  int pair_of(Index from, Index to) const {
    return pair_of_[static_cast<std::size_t>(from * n_ + to)];
  }
  int pairs() const { return static_cast<int>(rings_.size()); }
  Index to(int pair) const { return rings_[static_cast<std::size_t>(pair)].to; }

  // `count` agents departing on `pair` in the current step.
  void depart(int pair, Count count, Engine& engine);
  // `count` agents on `pair` at t = 0 (before the first step), with the renewal residual of the
  // pair's law left (model/transit_residual.hpp): slot k (joining at the end of step k) gets
  // those whose remaining time falls in (k tau, (k + 1) tau], a multinomial of
  // G((k + 1) tau) - G(k tau), G(t) = integral_0^t (1 - F) / mean, the last slot the rest.
  void start_in_transit(int pair, Count count, Engine& engine);
  // `count` agents on `pair` at t = 0 that all arrive at time `arrival` > 0: the slot of the step
  // that contains it, k tau < arrival <= (k + 1) tau (joining at its end, so exactly at
  // `arrival` when it is a multiple of tau; arrival_origins keeps it within the ring).
  void start_arriving(int pair, Count count, Time arrival);
  // Empties the current step's slot of `pair`: the agents that join its destination at the end
  // of this step.
  Count release(int pair) {
    Ring& ring = rings_[static_cast<std::size_t>(pair)];
    Count& slot = slots_[ring.offset + (step_ % ring.length)];
    const Count arrivals = slot;
    slot = 0;
    ring.in_transit -= arrivals;
    total_ -= arrivals;
    return arrivals;
  }
  // After every pair has departed and released: the next step.
  void next_step() { ++step_; }

  Count total() const { return total_; }
  Count in_transit(int pair) const { return rings_[static_cast<std::size_t>(pair)].in_transit; }
  void in_transit_to(CountVector& out) const;
  std::size_t slots() const { return slots_.size(); }

 private:
  struct Ring {
    Index to;
    std::uint64_t whole;        // m: whole steps of the delay
    double fraction;            // f: the share of a step's departures that waits m + 1 steps
    std::vector<double> split;  // random law: p_m of waiting m steps, m = 0 .. length - 1
    std::uint64_t length;
    std::size_t offset;  // of slot 0 in slots_
    Count in_transit = 0;
    TransitLaw law;
    double mean;
  };
  // The multinomial of `count` agents over the ring's offsets 0 .. length - 1 by these
  // probabilities (the last takes whoever is left).
  void spread(Ring& ring, Count count, const std::vector<double>& p, Engine& engine);

  Index n_;
  std::vector<int> pair_of_;
  std::vector<Ring> rings_;
  std::vector<Count> slots_;
  std::uint64_t step_ = 0;
  Count total_ = 0;
  double tau_;
};

}  // namespace popsim
