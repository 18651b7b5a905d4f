// rate.policy = "predictive": model-predictive rate tuning on popsim's own mean field.
//
// Every `period` (default d_max) the rule takes the state it observes (the in-game shares) and
// the departures still in transit (the engine's TransitView: the mean field's own flux
// history, the agents' switches with their times), continues the mean field of its model from
// there at each candidate rate, constant over the horizon H, and applies the rate of least
// cost (receding horizon: the next decision looks again). Candidates: 7 rates spaced
// geometrically from lambda_0 down to lambda_min, then 6 golden-section steps in log lambda
// between the best one's neighbours. Cost of a predicted path: the time T from now on which it
// stays in the neighbourhood (excess e = max(distance / target, transit / target) <= 1 from T
// to the horizon; T interpolated where e crosses 1), plus transit_weight times its transit
// integral up to T. A path not inside at the horizon gets T = H + ln(e(H)) / r, r the decay
// rate of e over the second half of the horizon (e falling geometrically), or a large multiple
// of H with e(H) when e does not fall. Ties keep the rate in force. A prediction stops as soon
// as it is outside past the best cost so far (it cannot win). While the rate in force keeps
// the population inside over the whole horizon, the rule only checks that (one prediction)
// and doubles its wait, up to 64 periods.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "popsim/control/predictor.hpp"
#include "popsim/model/problem.hpp"
#include "popsim/model/rate/external_rule.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

struct PredictiveSettings {
  double lambda0 = 1.0;
  double lambda_min = 0.01;
  double period = 1.0;
  double horizon = 25.0;
  double distance = 0.01;
  double transit = 1e-3;
  double transit_weight = 0.0;
};

// The cost of a predicted path (above); +infinity for a stopped one.
double predicted_cost(const PredictedPath& path, const PredictiveSettings& settings, Time horizon);

class PredictiveRule final : public RateRule {
 public:
  PredictiveRule(PredictiveSettings settings, std::shared_ptr<const MeanfieldPredictor> model);

  double initial_lambda() const override { return settings_.lambda0; }
  bool observe(const Observation& obs, double& lambda) override;
  std::unique_ptr<RateRule> clone() const override;
  std::string kind() const override { return "predictive"; }
  RuleWork work() const override { return work_; }

  // The rate the rule would choose from this state and history, and its predicted cost
  // (what observe applies at a decision time).
  struct Choice {
    double lambda;
    double cost;
  };
  Choice choose(const Vector& x, const TransitHistory& before, double current);
  const PredictiveSettings& settings() const { return settings_; }
  const MeanfieldPredictor& model() const { return *model_; }

 private:
  double cost_of(const Vector& x, const TransitHistory& before, double lambda, double bound);

  PredictiveSettings settings_;
  std::shared_ptr<const MeanfieldPredictor> model_;  // immutable, shared by clones
  Time next_ = 0.0;                                  // time of the next decision
  double wait_ = 0.0;  // current wait between decisions (period, doubled while settled)
  RuleWork work_;
  TransitHistory before_;  // scratch
};

// The rule for population `population` of `problem`, from its PredictiveSpec: the model is
// the problem with the spec's model errors, its equilibria computed once.
std::unique_ptr<RateRule> make_predictive_rule(const Problem& problem, int population);

}  // namespace popsim
