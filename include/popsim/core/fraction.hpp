// The simplest fraction near a double: its continued-fraction convergents, in order, until one is
// close enough. Used where a number is meant to be a ratio of whole numbers (two grid steps, the
// entries of an equilibrium of a game with rational data) and rounding has blurred it.
#pragma once

#include <cstdint>
#include <optional>

namespace popsim {

struct Fraction {
  std::int64_t numerator = 0;
  std::int64_t denominator = 1;
};

// The first convergent p / q of `value` > 0 with |p / q - value| <= relative_tolerance * value and
// q <= max_denominator; nullopt when there is none (or value is not a positive finite number of
// at most 1e12).
std::optional<Fraction> nearest_fraction(double value, std::int64_t max_denominator,
                                         double relative_tolerance);

}  // namespace popsim
