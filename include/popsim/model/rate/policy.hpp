// Revision-rate policies: lambda(t) and how it is tuned (rules: docs/scenario.md, "Rate
// policies"; each policy's header states its rule). One small interface shared by the
// mean-field solver (which observes x(t) after every step) and the agent simulators (which
// observe the empirical in-game shares every control_step). A policy only ever changes lambda
// inside observe(); between observations lambda is constant.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/rate/external_rule.hpp"
#include "popsim/model/rate/heuristic_policies.hpp"
#include "popsim/model/rate/measured_algorithm1.hpp"
#include "popsim/model/rate/observation.hpp"
#include "popsim/model/rate/schedule_policies.hpp"

namespace popsim {

struct FixedRate {
  double lambda = 1.0;

  double initial_lambda() const { return lambda; }
  // Never changes the rate.
  bool observe(const Observation& /*obs*/, double& /*lambda*/) { return false; }
};

// The paper's Algorithm 1 (section III). Requires the Smith protocol.
struct Algorithm1 {
  double lambda0 = 1.0;
  double delta = 0.25;  // 0 < delta < 1/2
  double M = 0.0;       // paper's Lemma 1 constant
  double B = 0.0;       // max ||DF||_2 over X_ext
  double rho = 0.25;    // Smith revision scale
  double d_max = 0.0;   // largest delay

  Time t_last = 0.0;  // t_k, the time of the last update

  double initial_lambda() const { return lambda0; }
  // At t >= t_k + 2 d_max: if f > 0 and gradS.Vbar + lambda_k f / (1 - delta) >= 0, set
  // lambda = -1/2 gradS.Vbar / f.
  bool observe(const Observation& obs, double& lambda);
};

class RatePolicy {
 public:
  using Model = std::variant<FixedRate, Algorithm1, MeasuredAlgorithm1, StepDown, TransitTarget,
                             PowerSchedule, RateTable, ExternalRule>;

  explicit RatePolicy(Model model);

  double lambda() const { return lambda_; }
  // Lets the policy look at the state at time obs.t; returns true when lambda changed (the
  // new value is in force from obs.t on, and recorded).
  bool observe(const Observation& obs);
  // Every rate in force, starting with [0, lambda_0].
  const std::vector<RateUpdate>& updates() const { return updates_; }
  std::string kind() const;
  const Model& model() const { return model_; }
  // The computation of a rule from above (ExternalRule); zero for the others.
  RuleWork work() const {
    const auto* external = std::get_if<ExternalRule>(&model_);
    return external != nullptr ? external->rule->work() : RuleWork{};
  }

 private:
  Model model_;
  double lambda_;
  std::vector<RateUpdate> updates_;
};

}  // namespace popsim
