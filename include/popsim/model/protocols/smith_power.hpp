// Pairwise comparison with a power of the payoff gap (Sandholm, "Pairwise comparison dynamics
// and evolutionary foundations for Nash equilibrium", 2010, whose revision protocols are
// rho_ij = phi(p_j - p_i) for a sign-preserving phi): an agent playing i that revises switches to
// j with probability rho [p_j - p_i]_+^k, k >= 1. k = 1 is Smith's protocol; larger k makes
// agents indifferent to small gains and eager for large ones.
#pragma once

#include <cmath>
#include <string_view>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/detail/kernel_tools.hpp"
#include "popsim/model/protocols/common.hpp"
#include "popsim/model/protocols/smith.hpp"

namespace popsim {

struct SmithPower {
  static constexpr std::string_view kName = "smith-power";
  // t -> [t]_+^k is convex and increasing for k >= 1, so Smith's argument holds: the largest
  // row sum sits at a vertex of X_ext for linear and congestion games.
  static constexpr bool kWorstAtVertices = true;
  static constexpr bool kAlwaysAdmissible = false;

  static constexpr const char* kScaleKey = RevisionScale::kScaleKey;

  // Own members rather than RevisionScale's, so that SmithPower{rho, k} initialises both.
  double rho = 0.25;
  double k = 2.0;

  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    RevisionScale::describe(self, f);
    f.at_least("k", self.k, 1.0);
  }
  double scale() const { return rho; }

  // [gap]_+^k; squares are multiplied out (pow's cost, the same correctly rounded value).
  static double gain(double gap, double k) {
    if (!(gap > 0.0)) return 0.0;
    return k == 2.0 ? gap * gap : std::pow(gap, k);
  }

  void switch_probabilities(const Vector& /*x*/, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    out.resize(n, n);
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : rho * gain(p[j] - p[i], k);
  }

  double pair_flux(double x_from, const Vector& p, Index from, Index to) const {
    return x_from * rho * gain(p[to] - p[from], k);
  }

  // Kinks where a gap changes sign, as for Smith (for k > 1 the slope no longer jumps there,
  // but higher derivatives do).
  static std::vector<SwitchingFunction> switching_functions(Index n) {
    return Smith::switching_functions(n);
  }

  double unit_row_sum(const Vector& /*x*/, const Vector& p, Index lowest) const {
    double sum = 0.0;
    for (Index j = 0; j < p.size(); ++j) sum += gain(p[j] - p[lowest], k);
    return sum;
  }

  // The agents' kernel: w_i = sum_j [p_j - p_i]_+^k, scale rho; O(n^2) per event (the sorted
  // running sums of Smith's kernel do not carry over to a power of the gap).
  class Kernel {
   public:
    static constexpr bool kUsesShares = false;
    Kernel(const SmithPower& protocol, Index /*n*/) : rho_(protocol.rho), k_(protocol.k) {}
    double scale() const { return rho_; }
    template <class X, class P>
    void compute(Index n, const X& /*x*/, const P& p, double* w) const {
      for (Index i = 0; i < n; ++i) w[i] = 0.0;
      for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
          const double gap = p[j] - p[i];
          w[i] += gain(gap, k_);
          w[j] += gain(-gap, k_);
        }
      }
    }
    template <class X, class P>
    Index destination(Index n, Index i, double u, const X& /*x*/, const P& p) const {
      const double pi = p[i];
      return kernel_detail::scan_destination(n, i, u, [&](Index j) { return gain(p[j] - pi, k_); });
    }

   private:
    double rho_;
    double k_;
  };
};

}  // namespace popsim
