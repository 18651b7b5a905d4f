// A pool of fixed-size blocks for the FIFOs of the fixed-delay stores (time_queue.hpp: arrival
// times per pair; arrival_queue.hpp: (time, pair) per delay). A FIFO takes a block when its tail
// is full and gives it back as soon as its head is read out, so the pool grows to the peak of the
// agents in transit and then allocates nothing. Block: any type with a `Block* next` link, which
// the free list reuses.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

namespace popsim {

template <class Block>
class BlockPool {
 public:
  Block* take() {
    if (free_ == nullptr) refill();
    Block* block = free_;
    free_ = block->next;
    return block;
  }
  void give(Block* block) {
    block->next = free_;
    free_ = block;
  }
  std::uint64_t bytes() const { return allocated_ * sizeof(Block); }

 private:
  // Allocates a chunk of blocks: a quarter of what exists, 4 to 256 of them (memory_estimate's
  // quarter spare).
  void refill() {
    const std::uint64_t count = std::clamp<std::uint64_t>(allocated_ / 4, 4, 256);
    chunks_.push_back(std::make_unique_for_overwrite<Block[]>(count));  // no zeroing
    Block* chunk = chunks_.back().get();
    for (std::uint64_t k = 0; k < count; ++k) give(chunk + k);
    allocated_ += count;
  }

  std::vector<std::unique_ptr<Block[]>> chunks_;
  Block* free_ = nullptr;
  std::uint64_t allocated_ = 0;
};

// A FIFO's chain of blocks of kPerBlock entries: the head block is read from head_index_ on, the
// tail block written up to tail_index_; a block goes back to the pool once read out. The
// entries' arrays are the derived FIFO's (TimeQueue, ArrivalQueue); a block with a `prev` link
// gets it set too.
template <class Block, std::uint32_t kPerBlock>
class BlockChain {
 public:
  bool empty() const { return count_ == 0; }
  std::uint64_t size() const { return count_; }

 protected:
  // Makes room for one entry at the tail (a new block when the tail one is full, also when the
  // queue is empty): the caller writes tail_ at tail_index_, then calls pushed().
  void reserve_tail(BlockPool<Block>& pool) {
    if (tail_index_ == kPerBlock) append_block(pool);
  }
  void pushed() {
    ++tail_index_;
    ++count_;
  }
  // Removes the front entry; on_empty() when that emptied the queue.
  template <class OnEmpty>
  void drop_front(BlockPool<Block>& pool, OnEmpty&& on_empty) {
    ++head_index_;
    --count_;
    if (head_index_ == kPerBlock || count_ == 0) {
      if (count_ == 0) on_empty();
      release_head(pool);
    }
  }

  Block* head_ = nullptr;
  Block* tail_ = nullptr;
  std::uint32_t head_index_ = 0;
  std::uint32_t tail_index_ = kPerBlock;  // "tail block full": the next push appends
  std::uint64_t count_ = 0;

 private:
  void append_block(BlockPool<Block>& pool) {
    Block* block = pool.take();
    block->next = nullptr;
    if constexpr (requires { block->prev; }) block->prev = tail_;
    if (tail_ == nullptr)
      head_ = block;
    else
      tail_->next = block;
    tail_ = block;
    tail_index_ = 0;
  }
  void release_head(BlockPool<Block>& pool) {
    Block* done = head_;
    if (count_ == 0) {  // empty: back to the initial state
      head_ = tail_ = nullptr;
      tail_index_ = kPerBlock;
    } else {
      head_ = done->next;
    }
    head_index_ = 0;
    pool.give(done);
  }
};

}  // namespace popsim
