#include "popsim/agents/detail/transit_queues.hpp"

namespace popsim {

TransitQueues::TransitQueues(const Delays& delays) : n_(delays.size()), earliest_(0) {
  queue_of_.assign(static_cast<std::size_t>(n_ * n_), kNoQueue);
  for (Index from = 0; from < n_; ++from) {
    for (Index to = 0; to < n_; ++to) {
      if (from != to && !delays.allowed(from, to)) queue_of_[from * n_ + to] = kForbidden;
      if (from == to || !delays.allowed(from, to) || !(delays.d(from, to) > 0.0)) continue;
      queue_of_[from * n_ + to] = static_cast<int>(fifos_.size());
      from_.push_back(from);
      to_.push_back(to);
      delay_.push_back(delays.d(from, to));
      fifos_.emplace_back();
    }
  }
  earliest_ = EarliestFront(queues());
}

void TransitQueues::in_transit_to(CountVector& out) const {
  out.setZero(n_);
  for (int q = 0; q < queues(); ++q) out[to_[q]] += size(q);
}

}  // namespace popsim
