#include "popsim/analysis/rate_policy.hpp"

#include <map>
#include <mutex>
#include <string>

#include "popsim/analysis/algorithm1_constants.hpp"
#include "popsim/analysis/quantities.hpp"
#include "popsim/core/error.hpp"

namespace popsim {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw InputError(InputLocation{"", 0, "rate." + key}, what);
}

double smith_rho(const GovernedConstants& governed, std::string_view policy) {
  const auto* smith = std::get_if<Smith>(&governed.protocol.model());
  if (smith == nullptr)
    fail("policy",
         std::string(policy) + " needs the smith protocol (its storage function is Smith's)");
  return smith->rho;
}

// What both forms of Algorithm 1 take from the problem: lambda_0, delta, Smith's rho, B and
// d_max (M is the paper's bound in one and measured in the other).
template <class Policy, class Spec>
Policy algorithm1_basics(const GovernedConstants& governed, const Spec& spec) {
  Policy policy;
  policy.lambda0 = spec.lambda;
  policy.delta = spec.delta;
  policy.rho = smith_rho(governed, Spec::kName);
  policy.B = spec.B ? *spec.B : governed.B;
  policy.d_max = governed.delays.max();
  return policy;
}

double period_or(const std::optional<double>& period, const GovernedConstants& governed,
                 double delays_multiple) {
  const double value = period ? *period : delays_multiple * governed.delays.max();
  if (!(value > 0.0)) fail("period", "is required when no delay is positive");
  return value;
}

std::mutex& factories_mutex() {
  static std::mutex mutex;
  return mutex;
}

std::map<std::string, RateRuleFactory, std::less<>>& factories() {
  static std::map<std::string, RateRuleFactory, std::less<>> installed;
  return installed;
}

RatePolicy external_rule(std::string_view policy, const Problem& problem, int population) {
  RateRuleFactory factory;
  {
    const std::lock_guard<std::mutex> lock(factories_mutex());
    const auto found = factories().find(policy);
    if (found != factories().end()) factory = found->second;
  }
  if (!factory)
    fail("policy", std::string(policy) +
                       " is built by the control layer, which this program did not install "
                       "(call popsim::install_control_policies(), control/install.hpp)");
  return RatePolicy(ExternalRule(factory(problem, population)));
}

struct Build {
  const GovernedConstants& problem;
  const Problem& whole;
  int population;  // -1 for the shared rate

  RatePolicy operator()(const FixedRateSpec& s) const { return RatePolicy(FixedRate{s.lambda}); }
  RatePolicy operator()(const Algorithm1Spec& s) const {
    auto policy = algorithm1_basics<Algorithm1>(problem, s);
    policy.M = s.M ? *s.M : algorithm1_M(problem.strategies, policy.rho, policy.B, problem.delays);
    return RatePolicy(policy);
  }
  RatePolicy operator()(const MeasuredAlgorithm1Spec& s) const {
    auto policy = algorithm1_basics<MeasuredAlgorithm1>(problem, s);
    policy.safety = s.safety;
    policy.window = s.window ? *s.window : policy.d_max;
    if (!(policy.window > 0.0)) fail("window", "is required when no delay is positive");
    return RatePolicy(policy);
  }
  RatePolicy operator()(const StepDownSpec& s) const {
    return RatePolicy(StepDown{.lambda0 = s.lambda,
                               .gamma = s.gamma,
                               .factor = s.factor,
                               .period = period_or(s.period, problem, 2.0),
                               .lambda_min = s.lambda_min,
                               .rho = storage_rho(problem.protocol)});
  }
  RatePolicy operator()(const TransitTargetSpec& s) const {
    return RatePolicy(TransitTarget{.lambda0 = s.lambda,
                                    .target = s.target,
                                    .target_tau = s.target_tau,
                                    .target_power = s.target_power,
                                    .gamma = s.gamma,
                                    .up = s.up,
                                    .period = period_or(s.period, problem, 1.0),
                                    .lambda_min = s.lambda_min});
  }
  RatePolicy operator()(const ScheduleSpec& s) const {
    return RatePolicy(PowerSchedule{
        .lambda0 = s.lambda, .tau = s.tau, .power = s.power, .resolution = s.resolution});
  }
  RatePolicy operator()(const RateTableSpec& s) const {
    if (s.table.empty()) fail("table", "is required");
    return RatePolicy(RateTable{.rows = s.table});
  }
  RatePolicy operator()(const PredictiveSpec& s) const {
    if (population < 0) fail("policy", std::string(s.kName) + " cannot be a shared rate");
    return external_rule(s.kName, whole, population);
  }
};

}  // namespace

RatePolicy make_rate_policy(const Problem& problem, int population) {
  const GovernedConstants governed = population_constants(problem, population);
  return std::visit(Build{governed, problem, population},
                    problem.populations[static_cast<std::size_t>(population)].rate);
}

RatePolicy make_shared_rate_policy(const Problem& problem) {
  const GovernedConstants governed = shared_constants(problem);
  return std::visit(Build{governed, problem, -1}, *problem.shared_rate);
}

void install_rate_rule_factory(std::string_view policy, RateRuleFactory factory) {
  const std::lock_guard<std::mutex> lock(factories_mutex());
  factories()[std::string(policy)] = std::move(factory);
}

}  // namespace popsim
