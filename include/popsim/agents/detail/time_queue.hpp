// FIFO queues of arrival times, one per transit pair of PairQueues (pair_queues.hpp), in blocks of
// a shared BlockPool: push writes at the tail block, pop reads at the head block. So the memory is
// that of the agents in transit, 8 bytes each, plus at most two partly used blocks per non-empty
// queue, whatever the flows between the pairs do.
#pragma once

#include <cstdint>

#include "popsim/agents/detail/block_pool.hpp"

namespace popsim {

inline constexpr std::uint32_t kTimesPerBlock = 127;  // a block is 1 KiB with its link

struct TimeBlock {
  double times[kTimesPerBlock];
  TimeBlock* next;
};
static_assert(sizeof(TimeBlock) == 1024);

using TimeBlockPool = BlockPool<TimeBlock>;

class TimeQueue : public BlockChain<TimeBlock, kTimesPerBlock> {
 public:
  double front() const { return head_->times[head_index_]; }
  // The last time pushed; only when not empty.
  double back() const { return tail_->times[tail_index_ - 1]; }

  void push_back(double time, TimeBlockPool& pool) {
    reserve_tail(pool);
    tail_->times[tail_index_] = time;
    pushed();
  }
  // f(time) for every time queued, earliest first.
  template <class F>
  void for_each(F&& f) const {
    const TimeBlock* block = head_;
    std::uint32_t i = head_index_;
    for (std::uint64_t k = 0; k < count_; ++k, ++i) {
      if (i == kTimesPerBlock) {
        block = block->next;
        i = 0;
      }
      f(block->times[i]);
    }
  }
  void pop_front(TimeBlockPool& pool) {
    drop_front(pool, [] {});
  }
};

}  // namespace popsim
