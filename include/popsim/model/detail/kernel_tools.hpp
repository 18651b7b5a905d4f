// Helpers the protocols' agent kernels share (model/protocols/*.hpp): keeping payoffs sorted,
// sums that leave one term out, and the scan that picks a destination. Internal.
#pragma once

#include <vector>

#include "popsim/core/nearly_sorted.hpp"
#include "popsim/core/types.hpp"

namespace popsim::kernel_detail {

// Up to this many strategies the O(n^2) double loop beats sorting.
inline constexpr Index kDirectLimit = 8;

// w[i] = sum over the j ranked above i in `order` (p ascending) of weight(j) (p_j - p_i). Each
// sum comes from the one ranked just above: for i below i' (p_i <= p_i'),
//   w_i = w_i' + W (p_i' - p_i),  W the weight ranked above i (i' included),
// a sum of terms >= 0 that is 0 exactly when no payoff of positive weight exceeds p_i. (The
// closed form sum_above weight_j p_j - W p_i cancels: with six payoffs of 1.18e18 and a seventh
// tied with them it leaves 1024 where the exact sum is 0, and the agent would "switch" to its
// own strategy.)
template <class Weight>
void gains_from_above(const std::vector<Index>& order, const Vector& p, Weight&& weight,
                      double* w) {
  std::size_t k = order.size() - 1;
  w[order[k]] = 0.0;  // the top payoff: nobody to switch to
  double above = weight(order[k]);
  while (k-- > 0) {
    const Index i = order[k], upper = order[k + 1];
    w[i] = w[upper] + above * (p[upper] - p[i]);
    above += weight(i);
  }
}

// out[i] = sum_{j != i} w[j], without the cancellation of (sum - w[i]).
inline void sums_excluding_self(Index n, const double* w, double* out) {
  double prefix = 0.0;
  for (Index i = 0; i < n; ++i) {
    out[i] = prefix;
    prefix += w[i];
  }
  double suffix = 0.0;
  for (Index i = n; i-- > 0;) {
    out[i] += suffix;
    suffix += w[i];
  }
}

// Scans j != i with weights weight(j) until the cumulative weight exceeds u; rounding can leave
// u just above the total, then the last j with positive weight is taken.
template <class Weight>
Index scan_destination(Index n, Index i, double u, Weight&& weight) {
  Index last = i;
  for (Index j = 0; j < n; ++j) {
    if (j == i) continue;
    const double w = weight(j);
    if (!(w > 0.0)) continue;
    if (u < w) return j;
    u -= w;
    last = j;
  }
  return last;
}

}  // namespace popsim::kernel_detail
