#include "popsim/agents/detail/random_transit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace popsim {

namespace {

// The calendar's first bucket width, until it measures the gaps between arrivals: a fraction of
// the shortest mean trip (any positive width orders exactly).
double first_width(const Delays& delays) {
  const TransitPairs pairs(delays);
  double shortest = std::numeric_limits<double>::infinity();
  for (int q = 0; q < pairs.queues(); ++q)
    shortest = std::min(shortest, delays.d(pairs.from(q), pairs.to(q)));
  return std::isfinite(shortest) ? shortest / 16.0 : 1.0;
}

}  // namespace

RandomTransit::RandomTransit(const Delays& delays, Engine& rng)
    : TransitPairs(delays), calendar_(first_width(delays)), rng_(&rng) {
  for (int q = 0; q < queues(); ++q) {
    const TransitLaw& law = delays.law_of(from(q), to(q));
    const double mean = delays.d(from(q), to(q));
    // TransitLaw::sample sums k exponentials for k <= 32 (beyond, Boost's gamma sampler).
    const int stages = law.is_chain() && law.stages() <= 32 ? law.stages() : 0;
    pairs_.push_back({law, mean, stages, mean / static_cast<double>(std::max(stages, 1))});
  }
  count_.assign(pairs_.size(), 0);
}

void RandomTransit::in_transit_to(CountVector& out) const {
  sum_by_destination(out, [this](int q) { return size(q); });
}

}  // namespace popsim
