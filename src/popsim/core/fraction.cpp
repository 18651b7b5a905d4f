#include "popsim/core/fraction.hpp"

#include <cmath>

namespace popsim {

std::optional<Fraction> nearest_fraction(double value, std::int64_t max_denominator,
                                         double relative_tolerance) {
  if (!(std::isfinite(value) && value > 0.0 && value <= 1e12)) return std::nullopt;
  // Convergents h / k: h_m = a_m h_{m-1} + h_{m-2}, likewise k, from the terms a_m.
  double rest = value;
  auto term = static_cast<std::int64_t>(std::floor(rest));
  std::int64_t h_prev = 1, h = term, k_prev = 0, k = 1;
  for (int m = 0; m < 64; ++m) {
    const double approximation = static_cast<double>(h) / static_cast<double>(k);
    if (h > 0 && std::abs(approximation - value) <= relative_tolerance * value)
      return Fraction{h, k};
    const double fraction = rest - std::floor(rest);
    if (!(fraction > 0.0)) break;
    rest = 1.0 / fraction;
    // A term above the largest denominator makes the next one larger still (k >= 1); checked
    // before multiplying, so that nothing overflows.
    if (!(rest <= static_cast<double>(max_denominator))) break;
    term = static_cast<std::int64_t>(std::floor(rest));
    const std::int64_t k_next = term * k + k_prev;
    if (k_next > max_denominator) break;
    const std::int64_t h_next = term * h + h_prev;  // about value * k_next <= 1e18
    h_prev = h, h = h_next;
    k_prev = k, k = k_next;
  }
  return std::nullopt;
}

}  // namespace popsim
