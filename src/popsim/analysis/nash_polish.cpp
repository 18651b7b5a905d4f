// The last step of every equilibrium search: entries that are fractions blurred by rounding are
// put back on the fraction. A linear game, or a congestion game with exponent 1, with decimal
// data has rational equilibria, and support solves find them only up to rounding: popsim check
// printed 0.3928571428571235 where 11/28 = 0.39285714285714285 is meant.
#include <algorithm>
#include <cmath>
#include <limits>

#include "nash_detail.hpp"
#include "popsim/analysis/nash.hpp"
#include "popsim/core/fraction.hpp"

namespace popsim::detail {
namespace {

constexpr std::int64_t kMaxDenominator = 1'000'000;
constexpr double kCloseEnough = 1e-9;  // relative: far beyond rounding, far below any real gap

// How far x is from solving its support system: the spread of the payoffs over the strategies
// in use, and the distance of the mass from 1.
double support_residual(const Game& game, const Vector& x) {
  const Vector p = game.payoff(x);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (Index i = 0; i < x.size(); ++i)
    if (x[i] > 0.0) low = std::min(low, p[i]), high = std::max(high, p[i]);
  return std::max(high - low, std::abs(x.sum() - 1.0) * p.cwiseAbs().maxCoeff());
}

}  // namespace

Vector polished_to_fractions(const Game& game, const Vector& x) {
  Vector polished = x;
  for (Index i = 0; i < x.size(); ++i) {
    if (x[i] == 0.0) continue;
    const std::optional<Fraction> f = nearest_fraction(x[i], kMaxDenominator, kCloseEnough);
    if (!f) return x;  // not every entry is a fraction: leave the point as the solve gave it
    polished[i] = static_cast<double>(f->numerator) / static_cast<double>(f->denominator);
  }
  // Rounding level of the residual: a few ulps of the payoffs. A wrong fraction 1e-9 away would
  // leave a spread of about 1e-9 times the payoffs' slope, far above it.
  const double scale = game.payoff(polished).cwiseAbs().maxCoeff();
  const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * scale;
  const double residual = support_residual(game, polished);
  if (!is_nash_equilibrium(game, polished) ||
      !(residual <= std::max(support_residual(game, x), rounding)))
    return x;
  return polished;
}

}  // namespace popsim::detail
