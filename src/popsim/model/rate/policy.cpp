#include "popsim/model/rate/policy.hpp"

#include <cmath>

#include "popsim/model/storage.hpp"

namespace popsim {

bool algorithm1_rule(const Observation& obs, double M, double B, double rho, double delta,
                     double& lambda) {
  const Vector grad = observed_storage_gradient(obs, rho);
  const Vector vbar = observed_vector_field(obs, rho);
  const double f = M * (B * vbar.norm() + grad.norm());
  if (!(f > 0.0)) return false;
  const double descent = grad.dot(vbar);
  // The paper takes gradS.Vbar <= 0 (delta-passivity); a non-negative value would give
  // lambda <= 0 and freeze the population, so such an instant is not an update.
  if (!(descent < 0.0)) return false;
  if (descent + lambda * f / (1.0 - delta) < 0.0) return false;
  lambda = -0.5 * descent / f;
  return true;
}

bool Algorithm1::observe(const Observation& obs, double& lambda) {
  if (!reached(obs.t, t_last + 2.0 * d_max)) return false;
  if (!algorithm1_rule(obs, M, B, rho, delta, lambda)) return false;
  t_last = obs.t;
  return true;
}

RatePolicy::RatePolicy(Model model)
    : model_(std::move(model)),
      lambda_(std::visit([](const auto& m) { return m.initial_lambda(); }, model_)) {
  updates_.push_back({0.0, lambda_});
}

bool RatePolicy::observe(const Observation& obs) {
  const bool changed = std::visit([&](auto& m) { return m.observe(obs, lambda_); }, model_);
  if (changed) updates_.push_back({obs.t, lambda_});
  return changed;
}

std::string RatePolicy::kind() const {
  struct Name {
    std::string operator()(const ExternalRule& r) const { return r.rule->kind(); }
    std::string operator()(const FixedRate&) const { return "fixed"; }
    std::string operator()(const Algorithm1&) const { return "algorithm1"; }
    std::string operator()(const MeasuredAlgorithm1&) const { return "algorithm1-measured"; }
    std::string operator()(const StepDown&) const { return "step-down"; }
    std::string operator()(const TransitTarget&) const { return "transit-target"; }
    std::string operator()(const PowerSchedule&) const { return "schedule"; }
    std::string operator()(const RateTable&) const { return "table"; }
  };
  return std::visit(Name{}, model_);
}

}  // namespace popsim
