// Pairwise proportional imitation: a revising agent playing i samples an opponent among the s
// agents in the game (j with probability x_j / s) and switches to j with probability
// rho [p_j - p_i]_+, so rho_ij = rho (x_j / s) [p_j - p_i]_+.
#pragma once

#include <string_view>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/detail/kernel_tools.hpp"
#include "popsim/model/protocols/common.hpp"
#include "popsim/model/protocols/smith.hpp"

namespace popsim {

struct Pairwise : RevisionScale {
  static constexpr std::string_view kName = "pairwise";
  static constexpr bool kWorstAtVertices = false;
  static constexpr bool kAlwaysAdmissible = false;

  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double s = x.sum();
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j)
        out(i, j) = (i == j || s <= 0.0) ? 0.0 : rho * (x[j] / s) * positive_part(p[j] - p[i]);
  }

  // Kinks: those of Smith, [p_j - p_i]_+ for every unordered pair.
  static std::vector<SwitchingFunction> switching_functions(Index n) {
    return Smith::switching_functions(n);
  }

  // The largest row sum at scale 1: every term is largest for the strategy of the lowest
  // payoff.
  double unit_row_sum(const Vector& x, const Vector& p, Index lowest) const {
    const double s = x.sum();
    if (s <= 0.0) return 0.0;
    double sum = 0.0;
    for (Index j = 0; j < p.size(); ++j) sum += (x[j] / s) * positive_part(p[j] - p[lowest]);
    return sum;
  }

  // The agents' kernel: w_i = sum_j x_j [p_j - p_i]_+, scale rho / s; beyond kDirectLimit
  // strategies from the payoffs kept sorted, as Smith's kernel does.
  class Kernel {
   public:
    static constexpr bool kUsesShares = true;
    Kernel(const Pairwise& pairwise, Index n) : rho_(pairwise.rho), order_(n) {
      for (Index k = 0; k < n; ++k) order_[k] = k;
    }
    double scale() const { return scale_; }
    double rho() const { return rho_; }
    template <class X, class P>
    void compute(Index n, const X& x, const P& p, double* w) {
      double s = 0.0;
      for (Index k = 0; k < n; ++k) s += x[k];
      scale_ = s > 0.0 ? rho_ / s : 0.0;
      if (n <= kernel_detail::kDirectLimit) {
        for (Index i = 0; i < n; ++i) {
          double sum = 0.0;
          for (Index j = 0; j < n; ++j) sum += x[j] * positive_part(p[j] - p[i]);
          w[i] = sum;
        }
        return;
      }
      sort_nearly_sorted(order_, p);
      kernel_detail::gains_from_above(
          order_, p, [&](Index j) { return x[j]; }, w);
    }
    template <class X, class P>
    Index destination(Index n, Index i, double u, const X& x, const P& p) const {
      const double pi = p[i];
      return kernel_detail::scan_destination(
          n, i, u, [&](Index j) { return x[j] * positive_part(p[j] - pi); });
    }

   private:
    double rho_;
    double scale_ = 0.0;  // rho / s of the last compute()
    std::vector<Index> order_;
  };
};

}  // namespace popsim
