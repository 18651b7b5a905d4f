// The revision protocols as the exact simulator needs them. compute() fills raw weights w_i
// with r_i = scale() * w_i, r_i = sum_{j != i} rho_ij(x, p) the total switch probability of an
// agent playing i; given i and u uniform on [0, w_i), destination() returns j with probability
// rho_ij / r_i. Keeping the common factor (rho, rho / s, 1 / sum exp) out of the per-strategy
// loops saves a pass per event. Both take the number of strategies n as an argument so that a
// simulator compiled for a fixed n gets fully unrolled loops. kUsesShares says whether x is
// read (if not, the simulator need not keep it current between resyncs). Same definitions as
// protocol/protocol.hpp (the tests check that they agree), but O(n) or O(n log n) per call and
// without allocation: Smith and pairwise sort the payoffs (insertion sort on the previous
// order, which an event barely changes) and use suffix sums.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/protocol.hpp"

namespace popsim {

namespace rate_detail {

// Up to this many strategies the O(n^2) double loop beats sorting.
inline constexpr Index kDirectLimit = 8;

// Keeps `order` sorted by ascending p; nearly sorted input costs O(n).
inline void sort_by_payoff(std::vector<Index>& order, const Vector& p) {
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

}  // namespace rate_detail

// rho_ij = rho [p_j - p_i]_+: w_i = sum_j [p_j - p_i]_+, scale rho.
class SmithRates {
 public:
  static constexpr bool kUsesShares = false;
  SmithRates(const Smith& smith, Index n) : rho_(smith.rho), order_(n) {
    for (Index k = 0; k < n; ++k) order_[k] = k;
  }
  double scale() const { return rho_; }
  void compute(Index n, const Vector& /*x*/, const Vector& p, double* w) {
    if (n <= rate_detail::kDirectLimit) {
      // Each unordered pair once: the gap counts for whichever of the two earns less.
      for (Index i = 0; i < n; ++i) w[i] = 0.0;
      for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
          const double gap = p[j] - p[i];
          w[i] += positive_part(gap);
          w[j] += positive_part(-gap);
        }
      }
      return;
    }
    rate_detail::sort_by_payoff(order_, p);
    double above_sum = 0.0;  // sum of the payoffs ranked above
    double above = 0.0;      // how many (ties add p_j - p_i = 0, so they may count)
    for (std::size_t k = order_.size(); k-- > 0;) {
      const Index i = order_[k];
      w[i] = positive_part(above_sum - above * p[i]);
      above_sum += p[i];
      above += 1.0;
    }
  }
  Index destination(Index n, Index i, double u, const Vector& /*x*/, const Vector& p) const {
    const double pi = p[i];
    return rate_detail::scan_destination(n, i, u,
                                         [&](Index j) { return positive_part(p[j] - pi); });
  }

 private:
  double rho_;
  std::vector<Index> order_;
};

// rho_ij = rho [p_j - pbar]_+, pbar the in-game average payoff: w_i = sum_{j != i} g_j with
// g_j = [p_j - pbar]_+, scale rho.
class BnnRates {
 public:
  static constexpr bool kUsesShares = true;
  BnnRates(const Bnn& bnn, Index n) : rho_(bnn.rho), gain_(n) {}
  double scale() const { return rho_; }
  void compute(Index n, const Vector& x, const Vector& p, double* w) {
    double s = 0.0, xp = 0.0;
    for (Index k = 0; k < n; ++k) {
      s += x[k];
      xp += x[k] * p[k];
    }
    const double pbar = s > 0.0 ? xp / s : 0.0;
    for (Index j = 0; j < n; ++j) gain_[j] = positive_part(p[j] - pbar);
    rate_detail::sums_excluding_self(n, gain_.data(), w);
  }
  Index destination(Index n, Index i, double u, const Vector& /*x*/, const Vector& /*p*/) const {
    return rate_detail::scan_destination(n, i, u, [&](Index j) { return gain_[j]; });
  }

 private:
  double rho_;
  std::vector<double> gain_;  // [p_j - pbar]_+ of the last compute()
};

// rho_ij = rho (x_j / s) [p_j - p_i]_+, s the in-game mass: w_i = sum_j x_j [p_j - p_i]_+,
// scale rho / s.
class PairwiseRates {
 public:
  static constexpr bool kUsesShares = true;
  PairwiseRates(const Pairwise& pairwise, Index n) : rho_(pairwise.rho), order_(n) {
    for (Index k = 0; k < n; ++k) order_[k] = k;
  }
  double scale() const { return scale_; }
  void compute(Index n, const Vector& x, const Vector& p, double* w) {
    double s = 0.0;
    for (Index k = 0; k < n; ++k) s += x[k];
    scale_ = s > 0.0 ? rho_ / s : 0.0;
    if (n <= rate_detail::kDirectLimit) {
      for (Index i = 0; i < n; ++i) {
        double sum = 0.0;
        for (Index j = 0; j < n; ++j) sum += x[j] * positive_part(p[j] - p[i]);
        w[i] = sum;
      }
      return;
    }
    rate_detail::sort_by_payoff(order_, p);
    double above_xp = 0.0;  // sum of x_j p_j over the strategies ranked above
    double above_x = 0.0;   // sum of x_j over the same
    for (std::size_t k = order_.size(); k-- > 0;) {
      const Index i = order_[k];
      w[i] = positive_part(above_xp - above_x * p[i]);
      above_xp += x[i] * p[i];
      above_x += x[i];
    }
  }
  Index destination(Index n, Index i, double u, const Vector& x, const Vector& p) const {
    const double pi = p[i];
    return rate_detail::scan_destination(n, i, u,
                                         [&](Index j) { return x[j] * positive_part(p[j] - pi); });
  }

 private:
  double rho_;
  double scale_ = 0.0;  // rho / s of the last compute()
  std::vector<Index> order_;
};

// rho_ij = e_j / sum_k e_k with e_j = exp((p_j - max p) / eta), j != i: w_i = sum_{j != i} e_j,
// scale 1 / sum_k e_k.
class LogitRates {
 public:
  static constexpr bool kUsesShares = false;
  LogitRates(const Logit& logit, Index n) : eta_(logit.eta), weight_(n) {}
  double scale() const { return scale_; }
  void compute(Index n, const Vector& /*x*/, const Vector& p, double* w) {
    double top = p[0];
    for (Index k = 1; k < n; ++k) top = std::max(top, p[k]);
    double total = 0.0;
    for (Index k = 0; k < n; ++k) {
      weight_[k] = std::exp((p[k] - top) / eta_);
      total += weight_[k];
    }
    scale_ = 1.0 / total;  // total >= 1: the best strategy has weight exp(0)
    rate_detail::sums_excluding_self(n, weight_.data(), w);
  }
  Index destination(Index n, Index i, double u, const Vector& /*x*/, const Vector& /*p*/) const {
    return rate_detail::scan_destination(n, i, u, [&](Index j) { return weight_[j]; });
  }

 private:
  double eta_;
  double scale_ = 1.0;
  std::vector<double> weight_;  // e_k of the last compute()
};

inline SmithRates make_rate_kernel(const Smith& m, Index n) {
  return {m, n};
}
inline BnnRates make_rate_kernel(const Bnn& m, Index n) {
  return {m, n};
}
inline PairwiseRates make_rate_kernel(const Pairwise& m, Index n) {
  return {m, n};
}
inline LogitRates make_rate_kernel(const Logit& m, Index n) {
  return {m, n};
}

}  // namespace popsim
