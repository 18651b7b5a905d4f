#include "popsim/agents/detail/time_grid.hpp"

#include "popsim/core/fraction.hpp"

namespace popsim {

// Within 1e-13: a ratio of decimal steps is off by a few ulps, while a ratio that only happens to
// lie near a fraction (pi) is off by about 1 / q^2. And with q <= 10^4, the times of ticks that
// differ, at most 10^8 control steps apart (check_agents), still differ by more than the drift
// 1e-13 t of the fraction: integer order is time order.
std::optional<GridClock> common_clock(double first_step, double second_step) {
  const std::optional<Fraction> ratio = nearest_fraction(first_step / second_step, 10'000, 1e-13);
  if (!ratio) return std::nullopt;
  return GridClock{ratio->numerator, ratio->denominator};
}

}  // namespace popsim
