// The agents in transit when transit times are random: arrivals no longer leave a pair in
// departure order, so one calendar queue of (arrival time, pair) over every agent in transit
// (arrival_calendar.hpp: O(1) per departure and arrival whatever the number m in transit, in
// the order of a binary heap of (time, pair), which it replaced: that cost O(log m)) takes the
// place of the FIFOs of pair_queues.hpp and delay_queues.hpp. The exact engine takes this store
// only when some allowed pair's law is not fixed (with_exact_engine); fixed delays keep the FIFOs.
// A fixed pair in a store with random ones simply draws its delay d_ji.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "popsim/agents/detail/arrival_calendar.hpp"
#include "popsim/agents/detail/transit_pairs.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class RandomTransit : public TransitPairs {
 public:
  // One pair per allowed ordered pair (j, i), j != i, with d(j, i) > 0; delays drawn from rng.
  RandomTransit(const Delays& delays, Engine& rng);

  double next_time() const { return calendar_.next_time(); }
  // A departure on `queue` at time t: arrives after a draw of the pair's law. Exponential and
  // Erlang trips of few stages are drawn here without TransitLaw::sample's dispatch, by the
  // same function it calls, so the same times (transit_store_test.cpp).
  void depart(int queue, double t) {
    const Pair& pair = pairs_[static_cast<std::size_t>(queue)];
    if (pair.stages > 0) {
      arrive_at(queue, t + sum_of_exponential_stages(pair.stages, pair.stage_mean, *rng_));
    } else {
      arrive_at(queue, t + pair.law.sample(pair.mean, *rng_));
    }
  }
  // An agent on `queue` that arrives at `arrival` (any order).
  void arrive_at(int queue, double arrival) {
    calendar_.push(arrival, queue);
    ++count_[static_cast<std::size_t>(queue)];
  }
  // Removes the earliest arrival (the lower pair on equal times) and returns its pair; only
  // when someone is in transit.
  int arrive() {
    assert(!calendar_.empty());
    const int queue = calendar_.pop();
    --count_[static_cast<std::size_t>(queue)];
    return queue;
  }

  Count total() const { return static_cast<Count>(calendar_.size()); }
  Count size(int queue) const { return count_[static_cast<std::size_t>(queue)]; }
  void in_transit_to(CountVector& out) const;
  std::uint64_t storage_bytes() const { return calendar_.storage_bytes(); }
  // At most this for m agents in transit at the peak (memory_estimate).
  static double bytes_bound(double peak) {
    return static_cast<double>(ArrivalCalendar::kFixedBytes) +
           peak * static_cast<double>(ArrivalCalendar::kBytesPerItemBound);
  }

 private:
  struct Pair {
    TransitLaw law;
    double mean;
    int stages;         // exponential or Erlang summed in depart: k; else 0 (law.sample)
    double stage_mean;  // mean / k
  };

  std::vector<Pair> pairs_;
  std::vector<Count> count_;
  ArrivalCalendar calendar_;
  Engine* rng_;
};

}  // namespace popsim
