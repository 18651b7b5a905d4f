// Logit choice with noise eta: a revising agent picks j with probability
// exp(p_j / eta) / sum_k exp(p_k / eta); picking its own strategy again means staying.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/detail/kernel_tools.hpp"
#include "popsim/model/protocols/common.hpp"

namespace popsim {

struct Logit {
  static constexpr std::string_view kName = "logit";
  static constexpr const char* kScaleKey = "eta";
  static constexpr bool kWorstAtVertices = false;
  // The probabilities are a distribution over all strategies for every eta.
  static constexpr bool kAlwaysAdmissible = true;

  double eta = 0.1;

  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("eta", self.eta);
  }
  double scale() const { return eta; }

  void switch_probabilities(const Vector& /*x*/, const Vector& p, Matrix& out) const {
    const Index n = p.size();
    const double top = p.maxCoeff();  // subtract the maximum: exp never overflows
    out.resize(n, n);
    double total = 0.0;
    for (Index j = 0; j < n; ++j) total += out(0, j) = std::exp((p[j] - top) / eta);
    // Every row has the same choice probabilities; row 0 holds the weights until the end.
    for (Index i = n - 1; i >= 0; --i)
      for (Index j = 0; j < n; ++j) out(i, j) = i == j ? 0.0 : out(0, j) / total;
  }

  // The rates are smooth: no kinks.
  static std::vector<SwitchingFunction> switching_functions(Index /*n*/) { return {}; }

  // The agents' kernel: w_i = sum_{j != i} e_j with e_j = exp((p_j - max p) / eta), scale
  // 1 / sum_k e_k.
  class Kernel {
   public:
    static constexpr bool kUsesShares = false;
    Kernel(const Logit& logit, Index n) : eta_(logit.eta), weight_(n) {}
    double scale() const { return scale_; }
    template <class X, class P>
    void compute(Index n, const X& /*x*/, const P& p, double* w) {
      double top = p[0];
      for (Index k = 1; k < n; ++k) top = std::max(top, p[k]);
      double total = 0.0;
      for (Index k = 0; k < n; ++k) {
        weight_[k] = std::exp((p[k] - top) / eta_);
        total += weight_[k];
      }
      scale_ = 1.0 / total;  // total >= 1: the best strategy has weight exp(0)
      kernel_detail::sums_excluding_self(n, weight_.data(), w);
    }
    template <class X, class P>
    Index destination(Index n, Index i, double u, const X& /*x*/, const P& /*p*/) const {
      return kernel_detail::scan_destination(n, i, u, [&](Index j) { return weight_[j]; });
    }

   private:
    double eta_;
    double scale_ = 1.0;
    std::vector<double> weight_;  // e_k of the last compute()
  };
};

}  // namespace popsim
