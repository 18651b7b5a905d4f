#include "popsim/rate/algorithm1_constants.hpp"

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

RatePolicy make_rate_policy(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  if (rate.policy == "fixed") return RatePolicy(FixedRate{rate.lambda});
  if (rate.policy == "algorithm1") {
    const auto* smith = std::get_if<Smith>(&scenario.protocol.model());
    if (smith == nullptr)
      throw InputError(InputLocation{scenario.source, 0, "rate.policy"},
                       "algorithm1 needs the smith protocol (its storage function is Smith's)");
    Algorithm1 policy;
    policy.lambda0 = rate.lambda;
    policy.delta = rate.delta;
    policy.rho = smith->rho;
    policy.B = rate.B ? *rate.B : jacobian_bound(scenario.game);
    policy.M = rate.M ? *rate.M
                      : algorithm1_M(scenario.strategies(), smith->rho, policy.B, scenario.delays);
    policy.d_max = scenario.delays.max();
    return RatePolicy(policy);
  }
  throw InputError(InputLocation{scenario.source, 0, "rate.policy"},
                   "unknown policy '" + rate.policy + "' (allowed: fixed, algorithm1)");
}

}  // namespace popsim
