#include <cmath>

#include "popsim/agents/detail/tau_leap_binomial.hpp"
#include "popsim/agents/detail/tau_leap_buckets.hpp"

namespace popsim {

namespace {

// d / tau = whole + fraction; a fraction within 1e-9 relative of 0 or 1 is rounding (1.0 / 0.1
// is 10 exactly, 0.3 / 0.1 is 2.9999999999999996) and snaps to the whole number.
struct StepsOfDelay {
  std::uint64_t whole;
  double fraction;
};

StepsOfDelay steps_of(double delay, double tau) {
  const double steps = delay / tau;
  const double nearest = std::round(steps);
  if (std::abs(steps - nearest) <= 1e-9 * std::max(1.0, steps))
    return {static_cast<std::uint64_t>(nearest), 0.0};
  const double whole = std::floor(steps);
  return {static_cast<std::uint64_t>(whole), steps - whole};
}

std::uint64_t ring_length(const StepsOfDelay& s) {
  return s.whole + (s.fraction > 0.0 ? 2 : 1);
}

}  // namespace

double TransitBuckets::slots_needed(const Delays& delays, double tau) {
  double total = 0.0;
  for (Index j = 0; j < delays.size(); ++j)
    for (Index i = 0; i < delays.size(); ++i)
      if (i != j && delays.d(j, i) > 0.0) {
        const double steps = delays.d(j, i) / tau;
        total += std::isfinite(steps) ? std::floor(steps) + 2.0 : steps;
      }
  return total;
}

TransitBuckets::TransitBuckets(const Delays& delays, double tau)
    : n_(delays.size()), pair_of_(static_cast<std::size_t>(n_ * n_), kNoPair) {
  std::size_t offset = 0;
  for (Index j = 0; j < n_; ++j)
    for (Index i = 0; i < n_; ++i) {
      if (i == j || !(delays.d(j, i) > 0.0)) continue;
      const StepsOfDelay s = steps_of(delays.d(j, i), tau);
      const std::uint64_t length = ring_length(s);
      pair_of_[static_cast<std::size_t>(j * n_ + i)] = static_cast<int>(rings_.size());
      rings_.push_back(Ring{i, s.whole, s.fraction, length, offset});
      offset += length;
    }
  slots_.assign(offset, 0);
}

void TransitBuckets::depart(int pair, Count count, Engine& engine) {
  if (count == 0) return;
  Ring& ring = rings_[static_cast<std::size_t>(pair)];
  const Count late = ring.fraction > 0.0 ? draw_binomial(engine, count, ring.fraction) : 0;
  slots_[ring.offset + (step_ + ring.whole) % ring.length] += count - late;
  if (late > 0) slots_[ring.offset + (step_ + ring.whole + 1) % ring.length] += late;
  ring.in_transit += count;
  total_ += count;
}

void TransitBuckets::in_transit_to(CountVector& out) const {
  out.setZero(n_);
  for (const Ring& ring : rings_) out[ring.to] += ring.in_transit;
}

}  // namespace popsim
