// The agents in transit, as arrival times. A switch j -> i with d_ji > 0 takes exactly d_ji,
// so the arrivals of one ordered pair leave in departure order: one FIFO per pair suffices
// (8 bytes per agent, a power-of-two ring that only grows). A small binary heap over the
// non-empty pairs, keyed by their earliest arrival, gives the next arrival in O(log n^2).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/delay/delays.hpp"

namespace popsim {

// A growable ring of arrival times: push at the back, pop at the front.
class ArrivalRing {
 public:
  bool empty() const { return count_ == 0; }
  std::uint64_t size() const { return count_; }
  std::uint64_t capacity() const { return data_ ? mask_ + 1 : 0; }
  double front() const { return data_.get()[head_]; }

  void push_back(double time) {
    if (!data_ || count_ == mask_ + 1) grow();
    data_.get()[(head_ + count_) & mask_] = time;
    ++count_;
  }
  void pop_front() {
    head_ = (head_ + 1) & mask_;
    --count_;
  }

 private:
  void grow();  // doubles the capacity (first allocation: 16), keeps the order

  struct Free {
    void operator()(double* p) const { std::free(p); }
  };
  std::unique_ptr<double, Free> data_;  // malloc'ed, so that grow() can realloc
  std::uint64_t mask_ = 0;
  std::uint64_t head_ = 0;
  std::uint64_t count_ = 0;
};

class TransitQueues {
 public:
  // One queue per ordered pair (j, i), j != i, with d(j, i) > 0.
  explicit TransitQueues(const Delays& delays);

  static constexpr int kNoQueue = -1;
  // The queue of switches j -> i, or kNoQueue when d(j, i) == 0 (the agent joins at once).
  int queue_of(Index from, Index to) const { return queue_of_[from * n_ + to]; }
  Index from(int queue) const { return from_[queue]; }
  Index to(int queue) const { return to_[queue]; }
  double delay(int queue) const { return delay_[queue]; }
  int queues() const { return static_cast<int>(rings_.size()); }

  // Earliest pending arrival, +infinity when nobody is in transit.
  double next_time() const {
    return heap_.empty() ? std::numeric_limits<double>::infinity() : heap_.front().time;
  }
  // Queue holding the earliest arrival; only when next_time() is finite.
  int next_queue() const { return heap_.front().queue; }

  // A departure on `queue` at time t: arrives at t + delay. Times pushed on one queue must not
  // decrease (they do not: departures are processed in time order).
  void depart(int queue, double t) {
    ArrivalRing& ring = rings_[queue];
    const double arrival = t + delay_[queue];
    ring.push_back(arrival);
    ++total_;
    if (ring.size() == 1) heap_push({arrival, queue});
  }
  // Removes the earliest arrival and returns its queue.
  int arrive() {
    const int queue = heap_.front().queue;
    ArrivalRing& ring = rings_[queue];
    ring.pop_front();
    --total_;
    if (ring.empty())
      heap_pop();
    else
      heap_replace_top({ring.front(), queue});
    return queue;
  }

  Count total() const { return total_; }
  Count size(int queue) const { return static_cast<Count>(rings_[queue].size()); }
  // Agents in transit to each strategy.
  void in_transit_to(CountVector& out) const;
  // Bytes held by the rings (their capacity, not their occupancy).
  std::uint64_t ring_bytes() const;

 private:
  struct Head {
    double time;
    int queue;
  };
  // Strict order with the queue index as tie-break, so equal times pop in a fixed order.
  static bool earlier(const Head& a, const Head& b) {
    return a.time < b.time || (a.time == b.time && a.queue < b.queue);
  }
  void heap_push(Head head) {
    std::size_t k = heap_.size();
    heap_.push_back(head);
    while (k > 0) {
      const std::size_t parent = (k - 1) / 2;
      if (!earlier(head, heap_[parent])) break;
      heap_[k] = heap_[parent];
      k = parent;
    }
    heap_[k] = head;
  }
  void heap_pop() {
    const Head last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) heap_replace_top(last);
  }
  // Puts `head` at the root and sifts it down.
  void heap_replace_top(Head head) {
    const std::size_t size = heap_.size();
    std::size_t k = 0;
    for (;;) {
      std::size_t child = 2 * k + 1;
      if (child >= size) break;
      if (child + 1 < size && earlier(heap_[child + 1], heap_[child])) ++child;
      if (!earlier(heap_[child], head)) break;
      heap_[k] = heap_[child];
      k = child;
    }
    heap_[k] = head;
  }

  Index n_;
  std::vector<int> queue_of_;
  std::vector<Index> from_, to_;
  std::vector<double> delay_;
  std::vector<ArrivalRing> rings_;
  std::vector<Head> heap_;  // reserved for every queue: never reallocates
  Count total_ = 0;
};

}  // namespace popsim
