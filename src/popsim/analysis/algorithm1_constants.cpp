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

namespace {

InputLocation rate_key(const Scenario& scenario, const std::string& key) {
  return InputLocation{scenario.source, 0, "rate." + key};
}

double smith_rho(const Scenario& scenario) {
  const auto* smith = std::get_if<Smith>(&scenario.protocol.model());
  if (smith == nullptr)
    throw InputError(
        rate_key(scenario, "policy"),
        scenario.rate.policy + " needs the smith protocol (its storage function is Smith's)");
  return smith->rho;
}

// What both forms of Algorithm 1 take from the scenario: lambda_0, delta, Smith's rho, B and
// d_max (M is the paper's bound in one and measured in the other).
template <class Policy>
Policy algorithm1_basics(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  Policy policy;
  policy.lambda0 = rate.lambda;
  policy.delta = rate.delta;
  policy.rho = smith_rho(scenario);
  policy.B = rate.B ? *rate.B : jacobian_bound(scenario.game);
  policy.d_max = scenario.delays.max();
  return policy;
}

RatePolicy paper_algorithm1(const Scenario& scenario) {
  auto policy = algorithm1_basics<Algorithm1>(scenario);
  policy.M = scenario.rate.M
                 ? *scenario.rate.M
                 : algorithm1_M(scenario.strategies(), policy.rho, policy.B, scenario.delays);
  return RatePolicy(policy);
}

RatePolicy measured_algorithm1(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  auto policy = algorithm1_basics<MeasuredAlgorithm1>(scenario);
  policy.safety = rate.safety;
  policy.window = rate.window ? *rate.window : policy.d_max;
  if (!(policy.window > 0.0))
    throw InputError(rate_key(scenario, "window"), "is required when no delay is positive");
  return RatePolicy(policy);
}

double period_or(const Scenario& scenario, double delays_multiple) {
  const double period =
      scenario.rate.period ? *scenario.rate.period : delays_multiple * scenario.delays.max();
  if (!(period > 0.0))
    throw InputError(rate_key(scenario, "period"), "is required when no delay is positive");
  return period;
}

RatePolicy step_down(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  const auto* smith = std::get_if<Smith>(&scenario.protocol.model());
  return RatePolicy(StepDown{.lambda0 = rate.lambda,
                             .gamma = rate.gamma,
                             .factor = rate.factor,
                             .period = period_or(scenario, 2.0),
                             .lambda_min = rate.lambda_min,
                             .rho = smith != nullptr ? smith->rho : 1.0});
}

RatePolicy transit_target(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  return RatePolicy(TransitTarget{.lambda0 = rate.lambda,
                                  .target = rate.target,
                                  .target_tau = rate.target_tau,
                                  .target_power = rate.target_power,
                                  .gamma = rate.gamma,
                                  .up = rate.up,
                                  .period = period_or(scenario, 1.0),
                                  .lambda_min = rate.lambda_min});
}

}  // namespace

RatePolicy make_rate_policy(const Scenario& scenario) {
  const RateSpec& rate = scenario.rate;
  if (rate.policy == "fixed") return RatePolicy(FixedRate{rate.lambda});
  if (rate.policy == "algorithm1") return paper_algorithm1(scenario);
  if (rate.policy == "algorithm1-measured") return measured_algorithm1(scenario);
  if (rate.policy == "step-down") return step_down(scenario);
  if (rate.policy == "transit-target") return transit_target(scenario);
  if (rate.policy == "schedule")
    return RatePolicy(PowerSchedule{.lambda0 = rate.lambda,
                                    .tau = rate.tau,
                                    .power = rate.power,
                                    .resolution = rate.resolution});
  if (rate.policy == "table") {
    if (rate.table.empty()) throw InputError(rate_key(scenario, "table"), "is required");
    return RatePolicy(RateTable{.rows = rate.table});
  }
  throw InputError(rate_key(scenario, "policy"),
                   "unknown policy '" + rate.policy +
                       "' (allowed: fixed, algorithm1, algorithm1-measured, step-down, "
                       "transit-target, schedule, table)");
}

}  // namespace popsim
