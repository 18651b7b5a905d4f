#include "popsim/agents/detail/arrival_queue.hpp"

#include <algorithm>

namespace popsim {

void BlockPool::refill() {
  const std::uint64_t count = std::clamp<std::uint64_t>(allocated_ / 4, 4, 256);
  chunks_.push_back(std::make_unique_for_overwrite<TimeBlock[]>(count));  // no zeroing
  TimeBlock* chunk = chunks_.back().get();
  for (std::uint64_t k = 0; k < count; ++k) give(chunk + k);
  allocated_ += count;
}

void ArrivalQueue::append_block(BlockPool& pool) {
  TimeBlock* block = pool.take();
  block->next = nullptr;
  if (tail_ == nullptr)
    head_ = block;
  else
    tail_->next = block;
  tail_ = block;
  tail_index_ = 0;
}

void ArrivalQueue::release_head(BlockPool& pool) {
  TimeBlock* done = head_;
  if (count_ == 0) {  // empty: back to the initial state
    head_ = tail_ = nullptr;
    tail_index_ = kTimesPerBlock;
  } else {
    head_ = done->next;
  }
  head_index_ = 0;
  pool.give(done);
}

}  // namespace popsim
