#include "popsim/agents/detail/transit_pairs.hpp"

namespace popsim {

TransitPairs::TransitPairs(const Delays& delays) : n_(delays.size()) {
  queue_of_.assign(static_cast<std::size_t>(n_ * n_), kNoQueue);
  for (Index from = 0; from < n_; ++from)
    for (Index to = 0; to < n_; ++to) {
      if (from == to) continue;
      if (!delays.allowed(from, to)) {
        queue_of_[from * n_ + to] = kForbidden;
        continue;
      }
      if (!(delays.d(from, to) > 0.0)) continue;
      queue_of_[from * n_ + to] = queues();
      from_.push_back(from);
      to_.push_back(to);
    }
}

}  // namespace popsim
