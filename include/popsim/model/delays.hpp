// Transit delays: d(j, i) is the time an agent switching from j to i spends out of the game.
// Finite, non-negative, zero diagonal (check_problem_structure). A move may be forbidden
// (moves between populations always are): its switch probability is zero in every protocol.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"

namespace popsim {

struct Delays {
  Matrix d;  // d(j, i) = transit time of a switch j -> i
  // forbidden[j * n + i] != 0: no agent ever switches j -> i. Empty: every move is allowed.
  std::vector<char> forbidden;

  bool allowed(Index from, Index to) const {
    return forbidden.empty() || forbidden[static_cast<std::size_t>(from * d.rows() + to)] == 0;
  }

  static Delays abs_diff(Index n, double scale);  // d_ji = scale * |i - j|
  static Delays uniform(Index n, double value);   // d_ji = value for j != i
  static Delays none(Index n);                    // no transit at all

  Index size() const { return d.rows(); }
  double max() const { return d.size() == 0 ? 0.0 : d.maxCoeff(); }
  // d_i = sum_j d_ji, the total delay into i (used by the paper's constant M).
  Vector into_totals() const { return d.colwise().sum().transpose(); }
};

}  // namespace popsim
