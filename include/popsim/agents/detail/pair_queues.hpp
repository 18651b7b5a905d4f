// The agents in transit with fixed delays, as arrival times in one FIFO per transit pair: a
// switch j -> i with d_ji > 0 takes exactly d_ji, so the arrivals of one ordered pair leave in
// departure order (time_queue.hpp: 8 bytes per agent in pooled blocks). PairFront tracks
// which pair arrives next (a scan of the fronts up to 8 pairs, a tournament tree beyond). The store
// of the three-strategy engine of one population, the paper's case (transit_store_for): its six
// pair fronts are a branch-free scan, and its 8-byte entries cost less per trip than DelayQueues'
// (time, pair) ones (delay_queues.hpp, the store of every other fixed-delay engine; bench/
// RESULTS.md, "Session 8: two transit stores"). Both hand out arrivals in the same order: time,
// then the lower transit queue.
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>
#include <vector>

#include "popsim/agents/detail/earliest_front.hpp"
#include "popsim/agents/detail/time_queue.hpp"
#include "popsim/agents/detail/transit_pairs.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class PairQueues : public TransitPairs {
 public:
  // One queue per ordered pair (j, i), j != i, with d(j, i) > 0.
  explicit PairQueues(const Delays& delays);
  // The interface of RandomTransit's (fixed delays draw nothing).
  PairQueues(const Delays& delays, Engine& /*rng*/) : PairQueues(delays) {}

  double delay(int queue) const { return delay_[queue]; }

  // Earliest pending arrival, +infinity when nobody is in transit.
  double next_time() const { return earliest_.time(); }
  // Queue holding the earliest arrival; only when next_time() is finite.
  int next_queue() const { return earliest_.key(); }

  // A departure on `queue` at time t: arrives at t + delay. Times pushed on one queue must not
  // decrease (they do not: departures are processed in time order); a FIFO per pair is only
  // the earliest-first order of arrivals because of that, so debug builds check it.
  void depart(int queue, double t) { arrive_at(queue, t + delay_[queue]); }
  // An agent on `queue` that arrives at `arrival`: not before the queue's last (departures, and
  // the agents already in transit at t = 0 placed in time order before them).
  void arrive_at(int queue, double arrival) {
    TimeQueue& fifo = fifos_[queue];
    assert(fifo.empty() || arrival >= fifo.back());
    fifo.push_back(arrival, pool_);
    ++total_;
    if (fifo.size() == 1) earliest_.insert(queue, arrival, queue);  // slot = key = the pair
  }
  // Removes the earliest arrival and returns its queue; only when someone is in transit.
  int arrive() {
    assert(total_ > 0 && next_time() < std::numeric_limits<double>::infinity());
    const int queue = earliest_.key();
    TimeQueue& fifo = fifos_[queue];
    fifo.pop_front(pool_);
    --total_;
    earliest_.advance_top(fifo.empty() ? std::numeric_limits<double>::infinity() : fifo.front(),
                          queue);
    return queue;
  }

  Count total() const { return total_; }
  Count size(int queue) const { return static_cast<Count>(fifos_[queue].size()); }
  // f(queue, arrival time) for every agent in transit.
  template <class F>
  void for_each_arrival(F&& f) const {
    for (int q = 0; q < queues(); ++q) fifos_[q].for_each([&](double t) { f(q, t); });
  }
  // Agents in transit to each strategy.
  void in_transit_to(CountVector& out) const;
  // Bytes of arrival-time storage allocated (the pool, used or free).
  std::uint64_t storage_bytes() const { return pool_.bytes(); }

 private:
  std::vector<double> delay_;
  TimeBlockPool pool_;  // before fifos_: they hand their blocks back to it
  std::vector<TimeQueue> fifos_;
  PairFront earliest_;
  Count total_ = 0;
};

}  // namespace popsim
