#include "popsim/agents/detail/random_transit.hpp"

namespace popsim {

RandomTransit::RandomTransit(const Delays& delays, Engine& rng) : n_(delays.size()), rng_(&rng) {
  queue_of_.assign(static_cast<std::size_t>(n_ * n_), kNoQueue);
  for (Index from = 0; from < n_; ++from)
    for (Index to = 0; to < n_; ++to) {
      if (from != to && !delays.allowed(from, to)) queue_of_[from * n_ + to] = kForbidden;
      if (from == to || !delays.allowed(from, to) || !(delays.d(from, to) > 0.0)) continue;
      queue_of_[from * n_ + to] = queues();
      from_.push_back(from);
      to_.push_back(to);
      pairs_.push_back({delays.law_of(from, to), delays.d(from, to)});
    }
  count_.assign(pairs_.size(), 0);
}

void RandomTransit::in_transit_to(CountVector& out) const {
  out.setZero(n_);
  for (int q = 0; q < queues(); ++q) out[to_[q]] += size(q);
}

}  // namespace popsim
