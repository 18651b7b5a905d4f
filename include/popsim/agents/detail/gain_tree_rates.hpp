// The Smith and pairwise protocols of many strategies as the exact simulator's incremental
// rates (ExactEngine's kIncremental path): a GainTree updated per changed payoff and count
// instead of all the weights recomputed per event. Chosen by with_exact_engine for games whose
// count changes move few payoffs (congestion games, linear games with sparse columns) from
// exact_detail::kGainTreeMinimum strategies; the law is the kernels' (tests/agents,
// tests/statistical/agents_same_law_test.cpp).
#pragma once

#include <utility>

#include "popsim/agents/detail/gain_tree.hpp"
#include "popsim/core/types.hpp"
#include "popsim/model/protocols/pairwise.hpp"
#include "popsim/model/protocols/smith.hpp"

namespace popsim {

// Pairwise = false: Smith, rho_ij = rho [p_j - p_i]_+ (destination weights 1). Pairwise = true:
// rho_ij = rho (x_j / s) [p_j - p_i]_+ = rho (c_j / C) [p_j - p_i]_+ (weights c_j; C = s N, the
// agents in the game, folded into the scale), as GapRates does.
template <bool Pairwise>
class GainTreeRates {
 public:
  static constexpr bool kUsesShares = false;
  static constexpr bool kIncremental = true;

  GainTreeRates(double rho, Index n) : rho_(rho), tree_(n) {}

  double scale() const {
    if constexpr (Pairwise) {
      const double in_game = tree_.total_weight();
      return in_game > 0.0 ? rho_ / in_game : 0.0;
    } else {
      return rho_;
    }
  }
  // Everything from the counts and payoffs p (x: unused; the interface of the kernels).
  template <class C, class X, class P>
  void rebuild(const C& counts, const X& /*x*/, const P& p) {
    tree_.rebuild(counts, p);
  }
  void payoff_changed(Index i, double payoff) { tree_.set_payoff(i, payoff); }
  void count_changed(Index i, Count count, double /*share*/) {
    tree_.set_count(i, static_cast<double>(count));
  }
  void commit() { tree_.commit(); }
  // sum_i c_i r_i at scale 1.
  double total() const { return tree_.total(); }
  std::pair<Index, Index> sample(double u) const { return tree_.sample(u); }

 private:
  double rho_;
  GainTree<Pairwise> tree_;
};

inline GainTreeRates<false> make_gain_tree_rates(const Smith& smith, Index n) {
  return {smith.rho, n};
}
inline GainTreeRates<true> make_gain_tree_rates(const Pairwise& pairwise, Index n) {
  return {pairwise.rho, n};
}

}  // namespace popsim
