// Output and control times t_k = k * step, k = 0 .. last, computed from the integer k (never
// by repeated addition). When 1/step is an integer (0.1, 0.01, 0.25, ...) t_k = k / (1/step),
// which is the double nearest to the decimal time: 3 * 0.1 gives 0.30000000000000004, 3 / 10
// gives 0.3, and an output time then coincides exactly with the control time 30 / 100.
//
// Which of two grids comes first is decided on a common clock (GridClock), never by comparing
// their rounded times: with output_step 0.3 and control_step 0.1, 3 * 0.3 is 0.8999999999999999
// but 9 / 10 is 0.9, and compared as doubles the output row at 0.9 would come before the control
// tick at 0.9 that should precede it.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "popsim/core/types.hpp"

namespace popsim {

class TimeGrid {
 public:
  TimeGrid(double step, double horizon)
      : step_(step),
        per_unit_(std::round(1.0 / step)),
        reciprocal_integer_(std::abs(1.0 / step - per_unit_) <= 1e-9 * per_unit_),
        // a few ulps of slack: horizon 30 with step 0.1 must include t = 30.
        last_(static_cast<std::int64_t>(std::floor(horizon / step + 1e-9))) {}

  Time time(std::int64_t k) const {
    const double kd = static_cast<double>(k);
    return reciprocal_integer_ ? kd / per_unit_ : kd * step_;
  }
  std::int64_t points() const { return last_ + 1; }

 private:
  double step_;
  double per_unit_;
  bool reciprocal_integer_;
  std::int64_t last_;
};

// Two steps as whole multiples of a common base step b: first = a b, second = c b, a and c
// coprime. Point k of the first grid is tick k a of the base, point m of the second tick m c, so
// integers say which comes first and when they coincide.
struct GridClock {
  std::int64_t first_ticks = 1;
  std::int64_t second_ticks = 1;
};

// The clock of two positive steps whose ratio is a fraction a / c with c <= 10^4 (within 1e-13
// relative: 0.3 / 0.1 is 2.9999999999999996, taken as 3 / 1); nullopt when there is none.
std::optional<GridClock> common_clock(double first_step, double second_step);

}  // namespace popsim
