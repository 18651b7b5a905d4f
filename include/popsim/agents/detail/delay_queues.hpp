// The agents in transit with fixed delays, as arrivals (time, transit queue). A switch j -> i
// with d_ji > 0 takes exactly d_ji, so the departures of all the pairs that share one delay
// arrive in departure order: one FIFO per distinct delay suffices (arrival_queue.hpp: 12 bytes
// per agent in pooled blocks), and EarliestFront tracks which FIFO arrives next over the
// distinct delays (n - 1 of them for delays |i - j| d, against n (n - 1) pairs). The agents
// in transit at t = 0 (arrive_at) are in no such order across pairs: they keep a FIFO per pair
// with their own EarliestFront, one more slot of the delays' one. Every arrival leaves in the
// order of a single sorted store: time, then the lower transit queue.
// The store of every exact engine with fixed delays but the three-strategy one of a single
// population (transit_store_for), which keeps PairQueues (pair_queues.hpp): with its six pairs
// the 8-byte entries of FIFOs per pair cost less per trip than the 12-byte (time, pair) ones
// (bench/RESULTS.md, "Session 8: the transit store, one FIFO per distinct delay").
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "popsim/agents/detail/arrival_queue.hpp"
#include "popsim/agents/detail/earliest_front.hpp"
#include "popsim/agents/detail/transit_pairs.hpp"
#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"

namespace popsim {

class DelayQueues : public TransitPairs {
 public:
  // One transit queue per ordered pair (j, i), j != i, with d(j, i) > 0.
  explicit DelayQueues(const Delays& delays);
  // The interface of RandomTransit's (fixed delays draw nothing).
  DelayQueues(const Delays& delays, Engine& /*rng*/) : DelayQueues(delays) {}

  // The distinct positive delays of the allowed moves: the FIFOs of departures.
  static int delay_groups(const Delays& delays);

  double delay(int queue) const { return delay_[queue]; }

  // Earliest pending arrival, +infinity when nobody is in transit.
  double next_time() const { return earliest_.time(); }
  // Transit queue of the earliest arrival; only when next_time() is finite.
  int next_queue() const { return earliest_.key(); }

  // A departure on `queue` at time t: arrives at t + delay. Departures come in time order, so
  // each delay's FIFO receives its arrivals in time order (debug builds check it).
  void depart(int queue, double t) {
    const int group = group_of_[queue];
    const double arrival = t + delay_[queue];  // its group's delay
    ArrivalQueue& fifo = groups_[group];
    if (fifo.push(arrival, queue, pool_)) [[unlikely]] {
      if (fifo.size() == 1)
        earliest_.insert(group, arrival, queue);
      else
        earliest_.advance_earlier(group, arrival, queue);  // a tie that goes first
    }
    ++total_;
    ++to_count_[to(queue)];
  }
  // An agent in transit at t = 0 on `queue` that arrives at `arrival`: not before the last one
  // given for that queue (start_in_transit gives each move's agents in time order).
  void arrive_at(int queue, double arrival);
  // Removes the earliest arrival and returns its queue; only when someone is in transit.
  int arrive() {
    assert(total_ > 0 && next_time() < std::numeric_limits<double>::infinity());
    const int group = earliest_.slot();
    if (group == initial_slot_) [[unlikely]]
      return arrive_initial();
    ArrivalQueue& fifo = groups_[group];
    const int queue = earliest_.key();
    fifo.pop_front(pool_);
    if (fifo.empty())
      earliest_.advance_top(kNever, 0);
    else
      earliest_.advance_top(fifo.front_time(), fifo.front_queue());
    --total_;
    --to_count_[to(queue)];
    return queue;
  }

  Count total() const { return total_; }
  // f(queue, arrival time) for every agent in transit, in no particular order.
  template <class F>
  void for_each_arrival(F&& f) const {
    const auto each = [&](double t, int q) { f(q, t); };
    for (const ArrivalQueue& fifo : groups_) fifo.for_each(each);
    if (initial_)
      for (const ArrivalQueue& fifo : initial_->fifos) fifo.for_each(each);
  }
  // Agents in transit to each strategy.
  void in_transit_to(CountVector& out) const { out = to_count_; }
  // Bytes of arrival storage allocated (the pool, used or free).
  std::uint64_t storage_bytes() const { return pool_.bytes(); }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  // The agents in transit at t = 0: a FIFO per transit queue, slot = key = the queue.
  struct Initial {
    explicit Initial(int queues) : fifos(static_cast<std::size_t>(queues)), front(queues) {}
    std::vector<ArrivalQueue> fifos;
    EarliestFront front;
  };

  int arrive_initial();

  std::vector<double> delay_;         // per transit queue
  std::vector<double> group_delay_;   // per FIFO (before group_of_: its initialiser fills it)
  std::vector<int> group_of_;         // per transit queue: its delay's FIFO
  ArrivalBlockPool pool_;             // owns the FIFOs' blocks
  std::vector<ArrivalQueue> groups_;  // one per distinct delay
  std::unique_ptr<Initial> initial_;  // made by the first arrive_at
  int initial_slot_;                  // after groups_' slots
  EarliestFront earliest_;            // over groups_, then the initial agents' slot
  Count total_ = 0;
  CountVector to_count_;  // agents in transit to each strategy
};

}  // namespace popsim
