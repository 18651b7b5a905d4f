#include "popsim/analysis/algorithm1_constants.hpp"

#include <cmath>

#include "popsim/core/error.hpp"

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
  };
  return std::visit(Bound{}, game.model());
}

double algorithm1_M(Index n, double rho, double B, const Delays& delays) {
  const double nd = static_cast<double>(n);
  return (1.0 + 2.0 * rho * B * std::sqrt(nd)) * nd * delays.into_totals().norm();
}

}  // namespace popsim
