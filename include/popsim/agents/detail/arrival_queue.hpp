// FIFO queues of arrivals (time, transit queue), one per distinct delay of DelayQueues
// (delay_queues.hpp), in blocks of a shared BlockPool (block_pool.hpp). A queue is a chain of
// blocks: push writes at the tail block, pop reads at the head block, and a block goes back to
// the pool's free list as soon as it is read out. So the memory is that of the agents in
// transit, 12 bytes each, plus at most two partly used blocks per non-empty queue,
// whatever the flows do; and once the pool has grown to the peak, nothing is allocated.
//
// A queue is kept in (time, transit queue) order, the order in which the exact engine's agents
// arrive (ties in time: the lower transit queue first): pushes never go back in time, and one
// that ties in time with the last ones but has a lower transit queue is moved before them (the
// rare case of two departures whose arrival times round to the same number).
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>

#include "popsim/agents/detail/block_pool.hpp"

namespace popsim {

inline constexpr std::uint32_t kArrivalsPerBlock = 84;  // a block is 1 KiB with its links

struct ArrivalBlock {
  double times[kArrivalsPerBlock];
  std::uint32_t queues[kArrivalsPerBlock];
  ArrivalBlock* next;  // also the pool's free list
  ArrivalBlock* prev;  // only read to place a tie (ArrivalQueue::place_tied)
};
static_assert(sizeof(ArrivalBlock) == 1024);

using ArrivalBlockPool = BlockPool<ArrivalBlock>;

class ArrivalQueue : public BlockChain<ArrivalBlock, kArrivalsPerBlock> {
 public:
  // The earliest arrival; only when not empty.
  double front_time() const { return head_->times[head_index_]; }
  int front_queue() const { return static_cast<int>(head_->queues[head_index_]); }
  // The last arrival pushed; only when not empty.
  double back_time() const { return last_time_; }
  int back_queue() const { return static_cast<int>(tail_->queues[tail_index_ - 1]); }

  // An arrival at `time` on transit queue `queue`, not before the last one. True when it is now
  // the front (the queue was empty, or it tied with the whole queue and goes first).
  bool push(double time, int queue, ArrivalBlockPool& pool) {
    assert(queue >= 0);
    assert(time >= last_time_);
    if (time == last_time_ && queue < back_queue()) [[unlikely]]
      return place_tied(time, queue, pool);
    append(time, static_cast<std::uint32_t>(queue), pool);
    return count_ == 1;
  }
  // f(time, queue) for every arrival queued, earliest first.
  template <class F>
  void for_each(F&& f) const {
    const ArrivalBlock* block = head_;
    std::uint32_t i = head_index_;
    for (std::uint64_t k = 0; k < count_; ++k, ++i) {
      if (i == kArrivalsPerBlock) {
        block = block->next;
        i = 0;
      }
      f(block->times[i], static_cast<int>(block->queues[i]));
    }
  }
  void pop_front(ArrivalBlockPool& pool) {
    drop_front(pool, [this] { last_time_ = -std::numeric_limits<double>::infinity(); });
  }

 private:
  void append(double time, std::uint32_t queue, ArrivalBlockPool& pool) {
    reserve_tail(pool);
    tail_->times[tail_index_] = time;
    tail_->queues[tail_index_] = queue;
    pushed();
    last_time_ = time;
  }
  // Appends, then moves the new arrival before the arrivals at the same time with higher
  // queues (only their queue numbers move: their times are all `time`).
  bool place_tied(double time, int queue, ArrivalBlockPool& pool);
  // The last time pushed, kept for the tie check of every push (no load through tail_); -infinity
  // when empty, which no time equals.
  double last_time_ = -std::numeric_limits<double>::infinity();
};

}  // namespace popsim
