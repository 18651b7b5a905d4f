// Binomial and multinomial draws for the tau-leap simulator, O(1) in the number of trials.
//
// Boost.Random's binomial_distribution is Hormann's BTRD (transformed rejection with
// decomposition) when (n + 1) min(p, 1 - p) >= 11 and inversion of the CDF (O(mean) < 11 steps)
// below; both return an integer in [0, n] (BTRD's quick-accept box lies inside [0, n] once the
// mean is 11 or more, every other candidate is range-checked), and n up to 10^12 is exact in a
// double, so the draw is exact for every population popsim allows. The one approximation: for
// inversion with huge n and tiny p, pow(1 - p, n) sees 1 - p rounded, a relative error of about
// 1e-16 / p in p (1e-5 for n = 10^12, p = 1e-11): far below the sampling noise.
#pragma once

#include <boost/random/binomial_distribution.hpp>
#include <cassert>

#include "popsim/core/random.hpp"
#include "popsim/core/types.hpp"

namespace popsim {

// Binomial(trials, p) with p clamped to [0, 1]; draws nothing when the answer is certain.
inline Count draw_binomial(Engine& engine, Count trials, double p) {
  if (trials <= 0 || !(p > 0.0)) return 0;
  if (p >= 1.0) return trials;
  boost::random::binomial_distribution<Count, double> binomial(trials, p);
  const Count k = binomial(engine);
  assert(k >= 0 && k <= trials);
  return k;
}

// Splits `trials` among categories with probabilities probability[0..size) (their sum at most
// 1; the rest is "none of them") by conditional binomials: category k gets
// Binomial(left, p_k / (1 - p_0 - ... - p_{k-1})). Writes the counts to out[0..size) and
// returns how many fell into some category; never more than `trials`.
template <class Probability>
Count draw_multinomial(Engine& engine, Count trials, Index size, Probability&& probability,
                       Count* out) {
  Count left = trials;
  double mass_left = 1.0;
  for (Index k = 0; k < size; ++k) {
    const double p = probability(k);
    const Count drawn =
        left > 0 && mass_left > 0.0 ? draw_binomial(engine, left, p / mass_left) : 0;
    out[k] = drawn;
    left -= drawn;
    mass_left -= p;
  }
  return trials - left;
}

}  // namespace popsim
