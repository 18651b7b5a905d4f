#include "popsim/analysis/algorithm1_constants.hpp"

#include <algorithm>
#include <cmath>

#include "popsim/core/error.hpp"
#include "sampling.hpp"

namespace popsim {

double jacobian_bound(const Game& game) {
  struct Bound {
    double operator()(const LinearGame& g) const {
      // Largest singular value: ||A||_2 (DF = A everywhere).
      return Eigen::JacobiSVD<Matrix>(g.A).singularValues()(0);
    }
    double operator()(const CongestionGame& g) const {
      // DF is diagonal with |entries| beta_i e x_i^(e-1), largest at x_i = 1 when e >= 1.
      return (g.beta.cwiseAbs() * g.exponent).maxCoeff();
    }
    double operator()(const CallableGame& g) const {
      // Nothing is known of DF: the maximum over the analysis' sample of X_ext, within about
      // 10^8 flops of SVDs (an estimate from below).
      const double cube = std::pow(static_cast<double>(g.size()), 3.0);
      const auto budget = static_cast<std::size_t>(std::clamp(1e8 / cube, 3.0, 5000.0));
      double bound = 0.0;
      for (const Vector& x : detail::extended_state_sample(g.size(), budget)) {
        const Matrix J = g.jacobian(x);
        if (!J.allFinite())
          throw RuntimeFailure("DF is not finite somewhere on X_ext (the bound B)");
        bound = std::max(bound, Eigen::JacobiSVD<Matrix>(J).singularValues()(0));
      }
      return bound;
    }
  };
  return std::visit(Bound{}, game.model());
}

double algorithm1_M(Index n, double rho, double B, const Delays& delays) {
  const double nd = static_cast<double>(n);
  return (1.0 + 2.0 * rho * B * std::sqrt(nd)) * nd * delays.into_totals().norm();
}

}  // namespace popsim
