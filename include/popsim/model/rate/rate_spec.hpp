// Which policy tunes the revision rate lambda, and its parameters, as plain data: one struct per
// policy (the rules are in docs/scenario.md, "Rate policies", and in each policy's header), with
// its name in scenario files (rate.policy) and its parameters described once (describe(), see
// core/parameters.hpp). analysis/rate_policy.hpp turns a spec into a running RatePolicy, with the
// constants that depend on the game (Algorithm 1's M and B, periods that default to multiples of
// d_max). Adding a policy: its spec here, its rule in a header of model/rate/, its case in
// make_rate_policy, tests and docs.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "popsim/core/error.hpp"

namespace popsim {

struct FixedRateSpec {
  static constexpr std::string_view kName = "fixed";
  double lambda = 1.0;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
  }
};

// The paper's Algorithm 1; M and B default to the paper's constants.
struct Algorithm1Spec {
  static constexpr std::string_view kName = "algorithm1";
  double lambda = 1.0;  // lambda_0
  double delta = 0.25;  // 0 < delta < 1/2
  std::optional<double> M = std::nullopt;
  std::optional<double> B = std::nullopt;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.between("delta", self.delta, 0.0, 0.5, "0 < delta < 1/2");
    f.optional_positive("M", self.M);
    f.optional_at_least("B", self.B, 0.0);  // 0 for a game whose payoffs never change
  }
};

// Algorithm 1 with M = safety * running max of |y'| / lambda^2, measured over windows of
// `window` time units (default d_max) while lambda has been constant for at least d_max.
struct MeasuredAlgorithm1Spec {
  static constexpr std::string_view kName = "algorithm1-measured";
  double lambda = 1.0;
  double delta = 0.25;
  std::optional<double> B = std::nullopt;
  double safety = 2.0;  // >= 1
  std::optional<double> window = std::nullopt;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.between("delta", self.delta, 0.0, 0.5, "0 < delta < 1/2");
    f.optional_at_least("B", self.B, 0.0);
    f.at_least("safety", self.safety, 1.0);
    f.optional_positive("window", self.window);
  }
};

// Every `period` (default 2 d_max), unless S-bar fell to at most `factor` times its value at the
// previous check, lambda *= gamma (never below lambda_min).
struct StepDownSpec {
  static constexpr std::string_view kName = "step-down";
  double lambda = 1.0;
  double gamma = 0.5;    // 0 < gamma < 1
  double factor = 0.95;  // 0 < factor < 1
  std::optional<double> period = std::nullopt;
  double lambda_min = 0.0;  // 0 <= lambda_min < lambda
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.between("gamma", self.gamma, 0.0, 1.0, "0 < gamma < 1");
    f.between("factor", self.factor, 0.0, 1.0, "0 < factor < 1");
    f.optional_positive("period", self.period);
    f.any("lambda_min", self.lambda_min);
  }
};

// target(t) = target / (1 + t / target_tau)^target_power; at most every `period` (default
// d_max): transit > target(t) -> lambda *= gamma; transit < target(t) / 2 -> lambda =
// min(lambda * up, lambda_0).
struct TransitTargetSpec {
  static constexpr std::string_view kName = "transit-target";
  double lambda = 1.0;
  double target = 0.01;  // 0 < target < 1
  double target_tau = 100.0;
  double target_power = 1.0;  // >= 0
  double gamma = 0.5;
  double up = 1.1;  // >= 1
  std::optional<double> period = std::nullopt;
  double lambda_min = 0.0;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.between("target", self.target, 0.0, 1.0, "0 < target < 1");
    f.positive("target_tau", self.target_tau);
    f.at_least("target_power", self.target_power, 0.0);
    f.between("gamma", self.gamma, 0.0, 1.0, "0 < gamma < 1");
    f.at_least("up", self.up, 1.0);
    f.optional_positive("period", self.period);
    f.any("lambda_min", self.lambda_min);
  }
};

// lambda(t) = lambda_0 / (1 + t / tau)^power, applied whenever it has moved by more than the
// relative `resolution` from the rate in force.
struct ScheduleSpec {
  static constexpr std::string_view kName = "schedule";
  double lambda = 1.0;
  double tau = 10.0;
  double power = 1.0;
  double resolution = 0.01;  // 0 < resolution < 1
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.positive("tau", self.tau);
    f.positive("power", self.power);
    f.between("resolution", self.resolution, 0.0, 1.0, "0 < resolution < 1");
  }
};

// [[t_0 = 0, lambda_0], [t_1, lambda_1], ...], times increasing, rates > 0.
struct RateTableSpec {
  static constexpr std::string_view kName = "table";
  std::vector<std::pair<double, double>> table;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.pairs("table", self.table);
  }
};

// Model-predictive: every `period` (default d_max) the policy continues the mean field from the
// state it observes and the departures still in transit, over `horizon` time units (default
// 50 d_max, at least 20 periods) for candidate rates in [lambda_min, lambda], and applies the
// rate whose predicted path enters the neighbourhood (distance to the nearest equilibrium <=
// `distance`, transit share <= `transit`) soonest, plus `transit_weight` times its predicted
// transit integral (control/predictive.hpp, docs/scenario.md). The model_* keys give the policy
// a deliberately wrong model of the population (the robustness study of docs/tuning.md):
// Smith's rho times model_rho, the delays times model_delays, every payoff-matrix entry times
// (1 +- model_payoffs) with a fixed pattern of signs.
struct PredictiveSpec {
  static constexpr std::string_view kName = "predictive";
  double lambda = 1.0;  // lambda_0, the largest rate
  double lambda_min = 0.01;
  std::optional<double> period = std::nullopt;
  std::optional<double> horizon = std::nullopt;
  double distance = 0.01;
  double transit = 1e-3;
  double transit_weight = 0.0;
  double step = 0.25;  // the prediction's mean-field step (at most the shortest delay)
  double model_rho = 1.0;
  double model_delays = 1.0;
  double model_payoffs = 0.0;
  template <class Self, class Fields>
  static void describe(Self& self, Fields& f) {
    f.positive("lambda", self.lambda);
    f.positive("lambda_min", self.lambda_min);
    f.optional_positive("period", self.period);
    f.optional_positive("horizon", self.horizon);
    f.between("distance", self.distance, 0.0, 1.0, "0 < distance < 1");
    f.between("transit", self.transit, 0.0, 1.0, "0 < transit < 1");
    f.at_least("transit_weight", self.transit_weight, 0.0);
    f.positive("step", self.step);
    f.positive("model_rho", self.model_rho);
    f.positive("model_delays", self.model_delays);
    f.between("model_payoffs", self.model_payoffs, -1.0, 1.0, "-1 < model_payoffs < 1");
  }
};

// The registry of rate policies, in the order the documentation lists them.
using RateSpec = std::variant<FixedRateSpec, Algorithm1Spec, MeasuredAlgorithm1Spec, StepDownSpec,
                              TransitTargetSpec, ScheduleSpec, RateTableSpec, PredictiveSpec>;

// lambda at t = 0 (a table's first rate).
double initial_lambda(const RateSpec& rate);

// The spec with every rate it holds (lambda, lambda_min, a table's rates) multiplied by
// `factor` > 0, its other parameters as they are: the same policy for a population that
// revises `factor` times as fast.
RateSpec scaled_rates(RateSpec rate, double factor);

// Every parameter's range and the spec's own rules beyond them: lambda_min below lambda, a
// table's rows. Keys are "<prefix>.<key>" (prefix "rate", or "population[2].rate").
void check_rate_spec(const RateSpec& rate, const std::string& prefix, Violations& out);

}  // namespace popsim
