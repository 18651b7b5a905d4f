// The agents in transit when transit times are random: arrivals no longer leave a pair in
// departure order, so one binary heap of (arrival time, pair) over every agent in transit
// (16 bytes each, O(log m) per departure and arrival for m in transit) replaces the FIFOs of
// transit_queues.hpp. The exact engine takes this store only when some allowed pair's law is
// not fixed (with_exact_engine); fixed delays keep the FIFOs. A fixed pair in a store with
// random ones simply draws its delay d_ji.
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "popsim/agents/detail/transit_pairs.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class RandomTransit : public TransitPairs {
 public:
  // One pair per allowed ordered pair (j, i), j != i, with d(j, i) > 0; delays drawn from rng.
  RandomTransit(const Delays& delays, Engine& rng);

  double next_time() const {
    return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.front().time;
  }
  // A departure on `queue` at time t: arrives after a draw of the pair's law.
  void depart(int queue, double t) {
    const Pair& pair = pairs_[static_cast<std::size_t>(queue)];
    arrive_at(queue, t + pair.law.sample(pair.mean, *rng_));
  }
  // An agent on `queue` that arrives at `arrival` (any order).
  void arrive_at(int queue, double arrival) {
    heap_.push_back({arrival, queue});
    std::push_heap(heap_.begin(), heap_.end(), Later{});
    ++count_[static_cast<std::size_t>(queue)];
  }
  // Removes the earliest arrival and returns its pair; only when someone is in transit.
  int arrive() {
    assert(!heap_.empty());
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    const int queue = heap_.back().queue;
    heap_.pop_back();
    --count_[static_cast<std::size_t>(queue)];
    return queue;
  }

  Count total() const { return static_cast<Count>(heap_.size()); }
  Count size(int queue) const { return count_[static_cast<std::size_t>(queue)]; }
  void in_transit_to(CountVector& out) const;
  std::uint64_t storage_bytes() const { return heap_.capacity() * sizeof(Arrival); }
  static constexpr std::size_t bytes_per_agent() { return sizeof(Arrival); }

 private:
  struct Arrival {
    double time;
    int queue;
  };
  // A max-heap of "later": the earliest arrival on top; ties to the lower pair.
  struct Later {
    bool operator()(const Arrival& a, const Arrival& b) const {
      return a.time > b.time || (a.time == b.time && a.queue > b.queue);
    }
  };
  struct Pair {
    TransitLaw law;
    double mean;
  };

  std::vector<Pair> pairs_;
  std::vector<Count> count_;
  std::vector<Arrival> heap_;
  Engine* rng_;
};

}  // namespace popsim
