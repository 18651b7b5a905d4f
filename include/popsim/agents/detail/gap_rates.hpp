// The Smith and pairwise switch rates of a few dozen strategies, recomputed per event from the
// payoffs in ascending order (ExactEngine's kFromPayoffs path). With the strategies ranked by
// payoff, p_(0) <= ... <= p_(n-1), every gain is a sum of the gaps between neighbours,
//   [p_j - p_i]_+ = sum_{rank i <= r < rank j} g_r,   g_r = p_(r+1) - p_(r),
// so the total the simulator needs is a sum of n - 1 terms,
//   T = sum_{i,j} c_i w_j [p_j - p_i]_+ = sum_r g_r C_r W_r,
// with C_r the agents ranked at or below r and W_r the destination weight ranked above r (Smith:
// w_j = 1, W_r = n - 1 - r; pairwise: w_j = c_j, W_r = N_in_game - C_r). Every term is >= 0 and
// every difference is between neighbours in order, so nothing cancels (the care of
// kernel_detail::gains_from_above, which sums the same gaps strategy by strategy, one after the
// other). The terms do not depend on each other: they are formed over blocks of kBlock ranks
// padded at the top (padding ranks repeat the top payoff: gap 0) with a sum per lane, so no
// chain of dependent additions runs through all the strategies. C_r is kept per count change (one
// rank's agents move: C_r moves by the same integer for every rank from it up; integers in doubles,
// exact). The order is the previous event's, checked per event (a gap < 0) and repaired by
// insertion sort (an event moves payoffs by O(1 / N): almost never a swap).
//
// The pair is drawn from one uniform: the gap r with probability of its term (blocks first,
// then within the block), the agent i among the C_r ranked at or below r in proportion to the
// counts, then the destination j among the ranks above r in proportion to w_j. Then
// P(i, j) = sum_{rank i <= r < rank j} g_r c_i w_j / T = c_i w_j [p_j - p_i]_+ / T: the law.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "popsim/core/nearly_sorted.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/protocols/pairwise.hpp"
#include "popsim/model/protocols/smith.hpp"

namespace popsim {

// Pairwise = false: Smith, rho_ij = rho [p_j - p_i]_+. Pairwise = true: rho_ij = rho (x_j / s)
// [p_j - p_i]_+ = rho (c_j / N_in_game) [p_j - p_i]_+ (weights c_j; 1 / N_in_game folded into
// the scale).
template <bool Pairwise>
class GapRates {
 public:
  static constexpr bool kUsesShares = false;
  static constexpr bool kFromPayoffs = true;
  static constexpr std::size_t kBlock = 4;  // terms() is written for blocks of 4

  GapRates(double rho, Index n)
      : rho_(rho),
        n_(static_cast<std::size_t>(n)),
        padded_((n_ + kBlock - 1) / kBlock * kBlock),
        order_(n_),
        at_(padded_ + 1),
        rank_(n_),
        count_(n_),
        payoff_(padded_ + 1),
        below_(padded_),
        above_(padded_),
        term_(padded_),
        block_(padded_ / kBlock) {
    // Smith's W_r: the strategies ranked above r; 0 from the top rank on (and in the padding).
    for (std::size_t r = 0; r < padded_; ++r)
      above_[r] = r + 1 < n_ ? static_cast<double>(n_ - 1 - r) : 0.0;
  }

  double rho() const { return rho_; }
  double scale() const {
    if constexpr (Pairwise) {
      const double in_game = below_[padded_ - 1];
      return in_game > 0.0 ? rho_ / in_game : 0.0;
    } else {
      return rho_;
    }
  }

  // Everything from the counts and payoffs p (x: unused; the interface of the kernels).
  template <class C, class X, class P>
  void rebuild(const C& counts, const X& /*x*/, const P& p) {
    for (std::size_t k = 0; k < n_; ++k) {
      count_[k] = static_cast<double>(counts[static_cast<Index>(k)]);
      order_[k] = static_cast<Index>(k);
    }
    std::stable_sort(order_.begin(), order_.end(), [&](Index a, Index b) { return p[a] < p[b]; });
    ranks_changed();
  }

  // Strategy k has `count` agents now.
  void count_changed(Index k, Count count) {
    const auto s = static_cast<std::size_t>(k);
    const double delta = static_cast<double>(count) - count_[s];
    count_[s] = static_cast<double>(count);
    // From its rank up (a loop from there measured faster than a masked one over all ranks).
    for (std::size_t r = rank_[s]; r < padded_; ++r) below_[r] += delta;
  }

  // The terms and T = sum_i c_i r_i at scale 1 for payoffs p (p[i] for strategy i).
  template <class P>
  double update(const P& p) {
    const double total = terms(p);
    if (!disordered_) return total;
    repair_order(p);
    return terms(p);
  }

  // The pair (from, to) for u uniform on [0, T).
  std::pair<Index, Index> sample(double u) const {
    // The block, then the rank within it, counted without branches (which gap is random).
    std::size_t b = 0;
    double before = 0.0, cumulative = 0.0;
    for (std::size_t k = 0; k + 1 < block_.size(); ++k) {
      cumulative += block_[k];
      const bool past = u >= cumulative;
      b += past ? 1 : 0;
      before = past ? cumulative : before;
    }
    std::size_t r = b * kBlock;
    cumulative = before;
    for (std::size_t k = 0; k + 1 < kBlock; ++k) {
      cumulative += term_[b * kBlock + k];
      const bool past = u >= cumulative;
      r += past ? 1 : 0;
      before = past ? cumulative : before;
    }
    // Only rounding (u at the total) lands on a zero term; then the last positive one.
    if (!(term_[r] > 0.0)) r = last_positive_term(before);
    const double gap = payoff_[r + 1] - payoff_[r];
    const double weight = weight_above(r);
    // The agent: a uniform on [0, C_r) in proportion to the counts ranked up to r.
    const double a = std::clamp((u - before) / (gap * weight), 0.0, below_[r]);
    std::size_t from = ranks_at_or_below(a);  // the first rank whose C exceeds a
    from = std::min(from, r);
    while (count_[static_cast<std::size_t>(at_[from])] <= 0.0) --from;  // rounding only
    const double below_from = from > 0 ? below_[from - 1] : 0.0;
    const double v =
        std::clamp((a - below_from) / count_[static_cast<std::size_t>(at_[from])], 0.0, 1.0);
    // The destination, from what is left of the uniform: a rank above r.
    std::size_t to;
    if constexpr (Pairwise) {
      to = ranks_at_or_below(below_[r] + v * weight);
      to = std::clamp(to, r + 1, n_ - 1);
      while (count_[static_cast<std::size_t>(at_[to])] <= 0.0) --to;  // rounding only
    } else {
      const auto step = static_cast<std::size_t>(v * weight);
      to = r + 1 + std::min(step, n_ - 2 - r);
    }
    return {at_[from], at_[to]};
  }

 private:
  // W_r; for pairwise 0 from the top rank on, where C_r is everyone (and the gaps are 0).
  double weight_above(std::size_t r) const {
    if constexpr (Pairwise)
      return below_[padded_ - 1] - below_[r];
    else
      return above_[r];
  }

  // Gathers the payoffs in rank order (the padding: the top one) and forms the terms, their
  // sums per block and in all, block by block: the loops over a block have a fixed trip count
  // and no branch, and each lane of a block has its own sums (one running sum would be a chain
  // of additions through every rank). The gather and the terms in one pass measured faster
  // than two passes, and than two lanes at a time by the compiler's vector extension.
  // disordered_: a gap < 0 was seen.
  template <class P>
  double terms(const P& p) {
    const Index* at = at_.data();
    const double* below = below_.data();
    double* payoff = payoff_.data();
    double* term = term_.data();
    double disorder[kBlock] = {}, total[kBlock] = {};
    double low = p[at[0]];
    payoff[0] = low;
    for (std::size_t r = 0; r < padded_; r += kBlock) {
      double q[kBlock + 1];
      q[0] = low;
      for (std::size_t k = 0; k < kBlock; ++k) q[k + 1] = payoff[r + k + 1] = p[at[r + k + 1]];
      low = q[kBlock];
      double t[kBlock];
      for (std::size_t k = 0; k < kBlock; ++k) {
        const double gap = q[k + 1] - q[k];
        disorder[k] += gap < 0.0 ? 1.0 : 0.0;
        t[k] = term[r + k] = gap * below[r + k] * weight_above(r + k);
        total[k] += t[k];
      }
      block_[r / kBlock] = (t[0] + t[1]) + (t[2] + t[3]);
    }
    disordered_ = (disorder[0] + disorder[1]) + (disorder[2] + disorder[3]) > 0.0;
    return (total[0] + total[1]) + (total[2] + total[3]);
  }

  // Insertion sort on the previous order (nearly sorted: O(n) plus the swaps).
  template <class P>
  void repair_order(const P& p) {
    sort_nearly_sorted(order_, p);
    ranks_changed();
  }

  // at_ (with its padding), rank_ and the cumulative counts C_r after order_ changed.
  void ranks_changed() {
    for (std::size_t r = 0; r <= padded_; ++r) at_[r] = order_[std::min(r, n_ - 1)];
    double below = 0.0;
    for (std::size_t r = 0; r < padded_; ++r) {
      if (r < n_) {
        rank_[static_cast<std::size_t>(at_[r])] = r;
        below += count_[static_cast<std::size_t>(at_[r])];
      }
      below_[r] = below;
    }
  }

  // How many ranks have C_r <= a (C is nondecreasing: the first rank whose C exceeds a).
  std::size_t ranks_at_or_below(double a) const {
    double ranks[kBlock] = {};  // per lane, as terms() sums
    for (std::size_t r = 0; r < padded_; r += kBlock)
      for (std::size_t k = 0; k < kBlock; ++k) ranks[k] += below_[r + k] <= a ? 1.0 : 0.0;
    return static_cast<std::size_t>((ranks[0] + ranks[1]) + (ranks[2] + ranks[3]));
  }

  // The last rank with a positive term, and the sum of the terms before it.
  std::size_t last_positive_term(double& before) const {
    std::size_t last = 0;
    for (std::size_t r = 0; r < padded_; ++r)
      if (term_[r] > 0.0) last = r;
    before = 0.0;
    for (std::size_t r = 0; r < last; ++r) before += term_[r];
    return last;
  }

  double rho_;
  std::size_t n_;
  std::size_t padded_;        // n rounded up to whole blocks
  std::vector<Index> order_;  // the strategies in ascending payoff order
  std::vector<Index> at_;     // order_ with its padding (the top one) for the gathers
  std::vector<std::size_t> rank_;
  std::vector<double> count_;   // c_k, per strategy
  std::vector<double> payoff_;  // p by rank (padded_ + 1: the last gap's upper end)
  std::vector<double> below_;   // C_r: agents ranked at or below r (padding: all of them)
  std::vector<double> above_;   // Smith's W_r
  std::vector<double> term_;    // g_r C_r W_r
  std::vector<double> block_;   // the terms' sum per block
  bool disordered_ = false;     // the last terms() saw a gap < 0
};

inline GapRates<false> make_gap_rates(const Smith& smith, Index n) {
  return {smith.rho, n};
}
inline GapRates<true> make_gap_rates(const Pairwise& pairwise, Index n) {
  return {pairwise.rho, n};
}

}  // namespace popsim
