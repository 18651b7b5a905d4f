#include "popsim/agents/transit_queues.hpp"

#include <cstdlib>
#include <cstring>
#include <new>

namespace popsim {

void ArrivalRing::grow() {
  const std::uint64_t old_capacity = capacity();
  const std::uint64_t new_capacity = old_capacity == 0 ? 16 : 2 * old_capacity;
  // realloc: large blocks are moved by remapping their pages, not by copying and touching
  // fresh memory (which costs page faults).
  void* bigger = std::realloc(data_.get(), new_capacity * sizeof(double));
  if (bigger == nullptr) throw std::bad_alloc();
  (void)data_.release();
  data_.reset(static_cast<double*>(bigger));
  // A wrapped ring [head, old end) + [0, head): move the second piece past the old end, so
  // the ring runs from head on without wrapping.
  if (head_ + count_ > old_capacity) {
    const std::uint64_t wrapped = head_ + count_ - old_capacity;
    std::memcpy(data_.get() + old_capacity, data_.get(), wrapped * sizeof(double));
  }
  mask_ = new_capacity - 1;
}

TransitQueues::TransitQueues(const Delays& delays) : n_(delays.size()) {
  queue_of_.assign(static_cast<std::size_t>(n_ * n_), kNoQueue);
  for (Index from = 0; from < n_; ++from) {
    for (Index to = 0; to < n_; ++to) {
      if (from == to || !(delays.d(from, to) > 0.0)) continue;
      queue_of_[from * n_ + to] = static_cast<int>(rings_.size());
      from_.push_back(from);
      to_.push_back(to);
      delay_.push_back(delays.d(from, to));
      rings_.emplace_back();
    }
  }
  heap_.reserve(rings_.size());
}

void TransitQueues::in_transit_to(CountVector& out) const {
  out.setZero(n_);
  for (int q = 0; q < queues(); ++q) out[to_[q]] += size(q);
}

std::uint64_t TransitQueues::ring_bytes() const {
  std::uint64_t bytes = 0;
  for (const ArrivalRing& ring : rings_) bytes += ring.capacity() * sizeof(double);
  return bytes;
}

}  // namespace popsim
