// FIFO queues of arrival times that share one pool of fixed-size blocks. A queue is a chain of
// blocks: push writes at the tail block, pop reads at the head block, and a block goes back to
// the pool's free list as soon as it is read out. So the memory is that of the agents in
// transit, 8 bytes each, plus at most two partly used blocks per non-empty queue, whatever the
// flows between the pairs do; and once the pool has grown to the peak, nothing is allocated.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace popsim {

inline constexpr std::uint32_t kTimesPerBlock = 127;  // a block is 1 KiB with its link

struct TimeBlock {
  double times[kTimesPerBlock];
  TimeBlock* next;
};

class BlockPool {
 public:
  TimeBlock* take() {
    if (free_ == nullptr) refill();
    TimeBlock* block = free_;
    free_ = block->next;
    return block;
  }
  void give(TimeBlock* block) {
    block->next = free_;
    free_ = block;
  }
  std::uint64_t bytes() const { return allocated_ * sizeof(TimeBlock); }

 private:
  void refill();  // allocates a chunk of blocks: a quarter of what exists, 4 to 256 of them

  std::vector<std::unique_ptr<TimeBlock[]>> chunks_;
  TimeBlock* free_ = nullptr;
  std::uint64_t allocated_ = 0;
};

class ArrivalQueue {
 public:
  bool empty() const { return count_ == 0; }
  std::uint64_t size() const { return count_; }
  double front() const { return head_->times[head_index_]; }
  // The last time pushed; only when not empty.
  double back() const { return tail_->times[tail_index_ - 1]; }

  void push_back(double time, BlockPool& pool) {
    if (tail_index_ == kTimesPerBlock) append_block(pool);  // also when empty
    tail_->times[tail_index_++] = time;
    ++count_;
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
  void pop_front(BlockPool& pool) {
    ++head_index_;
    --count_;
    if (head_index_ == kTimesPerBlock || count_ == 0) release_head(pool);
  }

 private:
  void append_block(BlockPool& pool);
  void release_head(BlockPool& pool);

  TimeBlock* head_ = nullptr;
  TimeBlock* tail_ = nullptr;
  std::uint32_t head_index_ = 0;
  std::uint32_t tail_index_ = kTimesPerBlock;  // "tail block full": the next push appends
  std::uint64_t count_ = 0;
};

}  // namespace popsim
