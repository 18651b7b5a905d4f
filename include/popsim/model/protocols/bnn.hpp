// Brown-von Neumann-Nash: an agent that revises switches to j with probability
// rho [p_j - pbar]_+, pbar = sum_k x_k p_k / s the average payoff of the s agents in the game
// (excess payoff over the average, whatever the agent plays now).
#pragma once

#include <string_view>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/detail/kernel_tools.hpp"
#include "popsim/model/protocols/common.hpp"

namespace popsim {

struct Bnn : RevisionScale {
  static constexpr std::string_view kName = "bnn";
  static constexpr bool kWorstAtVertices = false;
  static constexpr bool kAlwaysAdmissible = false;

  void switch_probabilities(const Vector& x, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double s = x.sum();
    const double pbar = s > 0.0 ? x.dot(p) / s : 0.0;
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : rho * positive_part(p[j] - pbar);
  }

  // Kinks: [p_j - pbar]_+ for every j.
  static std::vector<SwitchingFunction> switching_functions(Index n) {
    std::vector<SwitchingFunction> out;
    for (Index j = 0; j < n; ++j) out.push_back({j, -1});
    return out;
  }

  // The largest row sum at scale 1: rows differ only in the term [p_i - pbar]_+ they leave
  // out, smallest for the strategy of the lowest payoff.
  double unit_row_sum(const Vector& x, const Vector& p, Index lowest) const {
    const double s = x.sum();
    const double pbar = s > 0.0 ? x.dot(p) / s : 0.0;
    double sum = 0.0;
    for (Index j = 0; j < p.size(); ++j)
      if (j != lowest) sum += positive_part(p[j] - pbar);
    return sum;
  }

  // The agents' kernel: w_i = sum_{j != i} g_j with g_j = [p_j - pbar]_+, scale rho.
  class Kernel {
   public:
    static constexpr bool kUsesShares = true;
    Kernel(const Bnn& bnn, Index n) : rho_(bnn.rho), gain_(n) {}
    double scale() const { return rho_; }
    template <class X, class P>
    void compute(Index n, const X& x, const P& p, double* w) {
      double s = 0.0, xp = 0.0;
      for (Index k = 0; k < n; ++k) {
        s += x[k];
        xp += x[k] * p[k];
      }
      const double pbar = s > 0.0 ? xp / s : 0.0;
      for (Index j = 0; j < n; ++j) gain_[j] = positive_part(p[j] - pbar);
      kernel_detail::sums_excluding_self(n, gain_.data(), w);
    }
    template <class X, class P>
    Index destination(Index n, Index i, double u, const X& /*x*/, const P& /*p*/) const {
      return kernel_detail::scan_destination(n, i, u, [&](Index j) { return gain_[j]; });
    }

   private:
    double rho_;
    std::vector<double> gain_;  // [p_j - pbar]_+ of the last compute()
  };
};

}  // namespace popsim
