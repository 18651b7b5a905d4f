// The Smith protocol, the paper's: an agent playing i that revises switches to j with
// probability rho [p_j - p_i]_+ (pairwise comparison of payoffs, proportional to the gain).
#pragma once

#include <string_view>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/detail/kernel_tools.hpp"
#include "popsim/model/protocols/common.hpp"

namespace popsim {

struct Smith : RevisionScale {
  static constexpr std::string_view kName = "smith";
  // Row sums are convex in p and increasing in every gain: on a linear game (and a congestion
  // game, where x = e_i makes p_i lowest and every other payoff highest) the largest sits at a
  // vertex of X_ext.
  static constexpr bool kWorstAtVertices = true;
  static constexpr bool kAlwaysAdmissible = false;

  void switch_probabilities(const Vector& /*x*/, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : rho * positive_part(p[j] - p[i]);
  }

  // The mean field's departure flux x_from rho_{from,to}, per pair, without the n x n matrix.
  double pair_flux(double x_from, const Vector& p, Index from, Index to) const {
    return x_from * rho * positive_part(p[to] - p[from]);
  }

  // Kinks: [p_j - p_i]_+ for every unordered pair.
  static std::vector<SwitchingFunction> switching_functions(Index n) {
    std::vector<SwitchingFunction> out;
    for (Index i = 0; i < n; ++i)
      for (Index j = i + 1; j < n; ++j) out.push_back({j, i});
    return out;
  }

  // The largest row sum at scale 1 facing payoffs p; `lowest` earns the lowest payoff, and its
  // row is the largest (every gain p_j - p_i is largest for it).
  double unit_row_sum(const Vector& /*x*/, const Vector& p, Index lowest) const {
    double sum = 0.0;
    for (Index j = 0; j < p.size(); ++j) sum += positive_part(p[j] - p[lowest]);
    return sum;
  }

  // The agents' kernel (agents/detail/rate_kernels.hpp says what a kernel does): w_i = sum_j
  // [p_j - p_i]_+, scale rho. Beyond kDirectLimit strategies the payoffs are kept sorted
  // (insertion sort on the previous order, which an event barely changes) and the sums come
  // from the one ranked just above (kernel_detail::gains_from_above: no cancellation).
  class Kernel {
   public:
    static constexpr bool kUsesShares = false;
    Kernel(const Smith& smith, Index n) : rho_(smith.rho), order_(n) {
      for (Index k = 0; k < n; ++k) order_[k] = k;
    }
    double scale() const { return rho_; }
    double rho() const { return rho_; }
    template <class X, class P>
    void compute(Index n, const X& /*x*/, const P& p, double* w) {
      if (n <= kernel_detail::kDirectLimit) {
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
      sort_nearly_sorted(order_, p);
      kernel_detail::gains_from_above(
          order_, p, [](Index) { return 1.0; }, w);
    }
    template <class X, class P>
    Index destination(Index n, Index i, double u, const X& /*x*/, const P& p) const {
      const double pi = p[i];
      return kernel_detail::scan_destination(n, i, u,
                                             [&](Index j) { return positive_part(p[j] - pi); });
    }

   private:
    double rho_;
    std::vector<Index> order_;
  };
};

}  // namespace popsim
