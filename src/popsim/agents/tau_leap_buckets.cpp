#include <algorithm>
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

constexpr double kTail = 1e-9;  // an unbounded law is cut at its 1 - kTail quantile

// Steps a random law's ring needs: offsets up to the cut's step, plus one.
double random_length(const TransitLaw& law, double mean, double tau) {
  return std::ceil(law.quantile(mean, law.bounded() ? 1.0 : 1.0 - kTail) / tau) + 2.0;
}

// tau times the average of the law's distribution function over [a, a + tau]: exact for
// samples (E[(t - T)^+] differences), 8-point Gauss-Legendre otherwise (F is continuous there).
double integrated_cdf(const TransitLaw& law, double mean, double a, double tau) {
  if (law.family == TransitFamily::kEmpirical && !law.empirical->histogram()) {
    double sum = 0.0;
    for (double p : law.empirical->points) {
      const double t = mean * p;
      sum += std::max(a + tau - t, 0.0) - std::max(a - t, 0.0);
    }
    return sum / static_cast<double>(law.empirical->points.size());
  }
  static constexpr double kNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                       0.9602898564975363};
  static constexpr double kWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                         0.1012285362903763};
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    for (double side : {-1.0, 1.0})
      sum += kWeights[k] * law.cdf(mean, a + 0.5 * tau * (1.0 + side * kNodes[k]));
  return 0.5 * tau * sum;
}

// p_m = A_m - A_{m-1} over `length` offsets; the last takes the rest, so they sum to 1.
std::vector<double> random_split(const TransitLaw& law, double mean, double tau,
                                 std::uint64_t length) {
  std::vector<double> split;
  double previous = 0.0, total = 0.0;
  for (std::uint64_t m = 0; m + 1 < length; ++m) {
    const double average =
        std::min(1.0, integrated_cdf(law, mean, static_cast<double>(m) * tau, tau) / tau);
    split.push_back(std::max(0.0, average - previous));
    total += split.back();
    previous = std::max(previous, average);
  }
  split.push_back(std::max(0.0, 1.0 - total));
  return split;
}

}  // namespace

double TransitBuckets::slots_needed(const Delays& delays, double tau) {
  double total = 0.0;
  for (Index j = 0; j < delays.size(); ++j)
    for (Index i = 0; i < delays.size(); ++i)
      if (i != j && delays.d(j, i) > 0.0) {
        const TransitLaw& law = delays.law_of(j, i);
        const double steps =
            law.is_fixed() ? delays.d(j, i) / tau + 2.0 : random_length(law, delays.d(j, i), tau);
        total += std::isfinite(steps) ? std::floor(steps) : steps;
      }
  return total;
}

TransitBuckets::TransitBuckets(const Delays& delays, double tau)
    : n_(delays.size()), pair_of_(static_cast<std::size_t>(n_ * n_), kNoPair), tau_(tau) {
  std::size_t offset = 0;
  for (Index j = 0; j < n_; ++j)
    for (Index i = 0; i < n_; ++i) {
      if (i == j || !(delays.d(j, i) > 0.0)) continue;
      pair_of_[static_cast<std::size_t>(j * n_ + i)] = static_cast<int>(rings_.size());
      const TransitLaw& law = delays.law_of(j, i);
      if (law.is_fixed()) {
        const StepsOfDelay s = steps_of(delays.d(j, i), tau);
        const std::uint64_t length = ring_length(s);
        rings_.push_back(Ring{i, s.whole, s.fraction, {}, length, offset, 0, law, delays.d(j, i)});
        offset += length;
      } else {
        const auto length = static_cast<std::uint64_t>(random_length(law, delays.d(j, i), tau));
        rings_.push_back(Ring{i, 0, 0.0, random_split(law, delays.d(j, i), tau, length), length,
                              offset, 0, law, delays.d(j, i)});
        offset += length;
      }
    }
  slots_.assign(offset, 0);
}

void TransitBuckets::spread(Ring& ring, Count count, const std::vector<double>& split,
                            Engine& engine) {
  // The multinomial over the offsets by conditional binomials, until nobody is left.
  Count left = count;
  double mass_left = 1.0;
  for (std::uint64_t m = 0; m < ring.length && left > 0; ++m) {
    const double p = split[m];
    const Count drawn = m + 1 == ring.length ? left : draw_binomial(engine, left, p / mass_left);
    slots_[ring.offset + (step_ + m) % ring.length] += drawn;
    left -= drawn;
    mass_left -= p;
  }
  ring.in_transit += count;
  total_ += count;
}

void TransitBuckets::depart(int pair, Count count, Engine& engine) {
  if (count == 0) return;
  Ring& ring = rings_[static_cast<std::size_t>(pair)];
  if (!ring.split.empty()) return spread(ring, count, ring.split, engine);
  const Count late = ring.fraction > 0.0 ? draw_binomial(engine, count, ring.fraction) : 0;
  slots_[ring.offset + (step_ + ring.whole) % ring.length] += count - late;
  if (late > 0) slots_[ring.offset + (step_ + ring.whole + 1) % ring.length] += late;
  ring.in_transit += count;
  total_ += count;
}

void TransitBuckets::start_in_transit(int pair, Count count, Engine& engine) {
  if (count == 0) return;
  Ring& ring = rings_[static_cast<std::size_t>(pair)];
  // G at k tau: (k tau - integral_0^{k tau} F) / mean; a fixed delay d has F = 0 before d.
  std::vector<double> split;
  double integral = 0.0, previous = 0.0, total = 0.0;
  for (std::uint64_t k = 0; k + 1 < ring.length; ++k) {
    const double a = static_cast<double>(k) * tau_;
    const double b = a + tau_;
    integral += ring.law.is_fixed() ? std::max(0.0, b - std::max(a, ring.mean))
                                    : integrated_cdf(ring.law, ring.mean, a, tau_);
    const double g = std::clamp((b - integral) / ring.mean, previous, 1.0);
    split.push_back(g - previous);
    total += split.back();
    previous = g;
  }
  split.push_back(std::max(0.0, 1.0 - total));
  spread(ring, count, split, engine);
}

void TransitBuckets::start_arriving(int pair, Count count, Time arrival) {
  if (count == 0) return;
  Ring& ring = rings_[static_cast<std::size_t>(pair)];
  // The step k with k tau < arrival <= (k + 1) tau; a multiple of tau (within steps_of's
  // rounding) ends its step.
  const StepsOfDelay s = steps_of(arrival, tau_);
  const std::uint64_t step = s.fraction > 0.0 ? s.whole : std::max<std::uint64_t>(s.whole, 1) - 1;
  slots_[ring.offset + (step_ + std::min(step, ring.length - 1)) % ring.length] += count;
  ring.in_transit += count;
  total_ += count;
}

void TransitBuckets::in_transit_to(CountVector& out) const {
  out.setZero(n_);
  for (const Ring& ring : rings_) out[ring.to] += ring.in_transit;
}

}  // namespace popsim
