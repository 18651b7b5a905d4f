#include "popsim/model/transit_residual.hpp"

#include <algorithm>
#include <boost/random/gamma_distribution.hpp>
#include <boost/random/lognormal_distribution.hpp>
#include <cmath>

namespace popsim {

TransitResidual::TransitResidual(const TransitLaw& law, double mean) : law_(law), mean_(mean) {
  if (law.family != TransitFamily::kEmpirical) return;
  const EmpiricalShape& shape = *law.empirical;
  double sum = 0.0;
  if (!shape.histogram()) {
    for (double p : shape.points) cumulative_.push_back(sum += p);
  } else {
    for (std::size_t b = 0; b < shape.weights.size(); ++b)
      cumulative_.push_back(sum +=
                            shape.weights[b] * 0.5 * (shape.points[b] + shape.points[b + 1]));
  }
}

double TransitResidual::size_biased(Engine& rng) const {
  switch (law_.family) {
    case TransitFamily::kExponential:
      return mean_ * (exponential1(rng) + exponential1(rng));  // gamma(2): size-biased exp
    case TransitFamily::kErlang:
    case TransitFamily::kGamma: {
      // A gamma law of shape a size-biased is gamma of shape a + 1 with the same scale.
      boost::random::gamma_distribution<double> gamma(law_.shape + 1.0, mean_ / law_.shape);
      return gamma(rng);
    }
    case TransitFamily::kUniform: {
      // Density proportional to t on [lo, hi]: the inverse of its distribution function.
      const double lo = mean_ * (1.0 - law_.spread), hi = mean_ * (1.0 + law_.spread);
      return std::sqrt(lo * lo + uniform01(rng) * (hi * hi - lo * lo));
    }
    case TransitFamily::kLognormal: {
      // log T ~ N(mu, s^2) size-biased is N(mu + s^2, s^2).
      const double s2 = std::log1p(law_.cv * law_.cv);
      const double mu = std::log(mean_) - 0.5 * s2;
      boost::random::lognormal_distribution<double> lognormal(mu + s2, std::sqrt(s2));
      return lognormal(rng);
    }
    case TransitFamily::kEmpirical: {
      const EmpiricalShape& shape = *law_.empirical;
      const double u = uniform01(rng) * cumulative_.back();
      const auto k = static_cast<std::size_t>(
          std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin());
      const std::size_t at = std::min(k, cumulative_.size() - 1);
      if (!shape.histogram()) return mean_ * shape.points[at];
      const double lo = shape.points[at], hi = shape.points[at + 1];
      return mean_ * std::sqrt(lo * lo + uniform01(rng) * (hi * hi - lo * lo));
    }
    case TransitFamily::kFixed:
      break;
  }
  return mean_;
}

double TransitResidual::sample(Engine& rng) const {
  // 1 - U lies in (0, 1]: the remaining time is positive and at most the trip.
  return (1.0 - uniform01(rng)) * size_biased(rng);
}

std::vector<Index> transit_origins(const Delays& delays, Index to) {
  std::vector<Index> origins;
  for (Index j = 0; j < delays.size(); ++j)
    if (j != to && delays.allowed(j, to) && delays.d(j, to) > 0.0) origins.push_back(j);
  return origins;
}

std::vector<Index> arrival_origins(const Delays& delays, Index to, double arrival) {
  std::vector<Index> origins;
  for (const Index j : transit_origins(delays, to))
    if (delays.reach(j, to) >= arrival) origins.push_back(j);
  return origins;
}

double longest_reach_into(const Delays& delays, Index to) {
  double longest = 0.0;
  for (const Index j : transit_origins(delays, to))
    longest = std::max(longest, delays.reach(j, to));
  return longest;
}

}  // namespace popsim
