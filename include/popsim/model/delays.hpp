// Transit delays: d(j, i) is the time an agent switching from j to i spends out of the game.
// Finite, non-negative, zero diagonal (checked by the scenario loader).
#pragma once

#include "popsim/core/types.hpp"

namespace popsim {

struct Delays {
  Matrix d;  // d(j, i) = transit time of a switch j -> i

  static Delays abs_diff(Index n, double scale);  // d_ji = scale * |i - j|
  static Delays uniform(Index n, double value);   // d_ji = value for j != i
  static Delays none(Index n);                    // no transit at all

  Index size() const { return d.rows(); }
  double max() const { return d.size() == 0 ? 0.0 : d.maxCoeff(); }
  // d_i = sum_j d_ji, the total delay into i (used by the paper's constant M).
  Vector into_totals() const { return d.colwise().sum().transpose(); }
};

}  // namespace popsim
