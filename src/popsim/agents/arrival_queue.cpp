#include "popsim/agents/detail/arrival_queue.hpp"

namespace popsim {

bool ArrivalQueue::place_tied(double time, int queue, ArrivalBlockPool& pool) {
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

}  // namespace popsim
