#include "popsim/agents/detail/pair_queues.hpp"

namespace popsim {

PairQueues::PairQueues(const Delays& delays) : TransitPairs(delays), earliest_(queues()) {
  for (int q = 0; q < queues(); ++q) {
    delay_.push_back(delays.d(from(q), to(q)));
    fifos_.emplace_back();
  }
}

void PairQueues::in_transit_to(CountVector& out) const {
  sum_by_destination(out, [this](int q) { return size(q); });
}

}  // namespace popsim
