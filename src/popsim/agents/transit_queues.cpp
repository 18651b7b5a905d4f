#include "popsim/agents/detail/transit_queues.hpp"

namespace popsim {

TransitQueues::TransitQueues(const Delays& delays) : TransitPairs(delays), earliest_(0) {
  for (int q = 0; q < queues(); ++q) {
    delay_.push_back(delays.d(from(q), to(q)));
    fifos_.emplace_back();
  }
  earliest_ = EarliestFront(queues());
}

void TransitQueues::in_transit_to(CountVector& out) const {
  sum_by_destination(out, [this](int q) { return size(q); });
}

}  // namespace popsim
