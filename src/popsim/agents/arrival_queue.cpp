#include "popsim/agents/detail/arrival_queue.hpp"

#include <algorithm>

namespace popsim {

void BlockPool::refill() {
  const std::uint64_t count = std::clamp<std::uint64_t>(allocated_ / 4, 4, 256);
  chunks_.push_back(std::make_unique_for_overwrite<ArrivalBlock[]>(count));  // no zeroing
  ArrivalBlock* chunk = chunks_.back().get();
  for (std::uint64_t k = 0; k < count; ++k) give(chunk + k);
  allocated_ += count;
}

bool ArrivalQueue::place_tied(double time, int queue, BlockPool& pool) {
  const auto mine = static_cast<std::uint32_t>(queue);
  append(time, mine, pool);
  ArrivalBlock* block = tail_;
  std::uint32_t i = tail_index_ - 1;  // where `mine` goes, moving back
  while (block != head_ || i != head_index_) {
    ArrivalBlock* before = block;
    std::uint32_t j = i;
    if (j == 0) {
      before = block->prev;
      j = kArrivalsPerBlock;
    }
    --j;
    if (!(before->times[j] == time && before->queues[j] > mine)) break;
    block->queues[i] = before->queues[j];
    block = before;
    i = j;
  }
  block->queues[i] = mine;
  return block == head_ && i == head_index_;
}

void ArrivalQueue::append_block(BlockPool& pool) {
  ArrivalBlock* block = pool.take();
  block->next = nullptr;
  block->prev = tail_;
  if (tail_ == nullptr)
    head_ = block;
  else
    tail_->next = block;
  tail_ = block;
  tail_index_ = 0;
}

void ArrivalQueue::release_head(BlockPool& pool) {
  ArrivalBlock* done = head_;
  if (count_ == 0) {  // empty: back to the initial state
    head_ = tail_ = nullptr;
    tail_index_ = kArrivalsPerBlock;
    last_time_ = -std::numeric_limits<double>::infinity();
  } else {
    head_ = done->next;
  }
  head_index_ = 0;
  pool.give(done);
}

}  // namespace popsim
