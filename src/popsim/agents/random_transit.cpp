#include "popsim/agents/detail/random_transit.hpp"

namespace popsim {

RandomTransit::RandomTransit(const Delays& delays, Engine& rng) : TransitPairs(delays), rng_(&rng) {
  for (int q = 0; q < queues(); ++q)
    pairs_.push_back({delays.law_of(from(q), to(q)), delays.d(from(q), to(q))});
  count_.assign(pairs_.size(), 0);
}

void RandomTransit::in_transit_to(CountVector& out) const {
  sum_by_destination(out, [this](int q) { return size(q); });
}

}  // namespace popsim
