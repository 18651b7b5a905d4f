// Helpers the protocols' agent kernels share (model/protocols/*.hpp): keeping payoffs sorted,
// sums that leave one term out, and the scan that picks a destination. Internal.
#pragma once

#include <vector>

#include "popsim/core/types.hpp"

namespace popsim::kernel_detail {

// Up to this many strategies the O(n^2) double loop beats sorting.
inline constexpr Index kDirectLimit = 8;

// Keeps `order` sorted by ascending p; nearly sorted input costs O(n).
template <class Payoffs>
void sort_by_payoff(std::vector<Index>& order, const Payoffs& p) {
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Index moving = order[k];
    std::size_t m = k;
    while (m > 0 && p[order[m - 1]] > p[moving]) {
      order[m] = order[m - 1];
      --m;
    }
    order[m] = moving;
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
