// A rate rule that lives above this layer: the predictive policy integrates the mean field
// ahead (control/predictive.hpp), which the model and analysis layers may not include. It
// reaches the engines through this interface; analysis/rate_policy.hpp builds it with the
// factory that the upper layers install (docs/architecture.md, "Rate rules from above").
#pragma once

#include <memory>
#include <string>

#include "popsim/model/rate/observation.hpp"

namespace popsim {

// What a rule's own computation has cost so far (tune-bench reports it per decision).
struct RuleWork {
  long decisions = 0;    // times the rule chose a rate
  long predictions = 0;  // model runs it made for them
  double seconds = 0.0;  // wall time spent deciding
};

class RateRule {
 public:
  virtual ~RateRule() = default;
  virtual double initial_lambda() const = 0;
  // As every policy's observe: true when lambda changed.
  virtual bool observe(const Observation& obs, double& lambda) = 0;
  virtual std::unique_ptr<RateRule> clone() const = 0;
  virtual std::string kind() const = 0;
  virtual RuleWork work() const { return {}; }

 protected:
  RateRule() = default;
  RateRule(const RateRule&) = default;
  RateRule& operator=(const RateRule&) = default;
};

// A RatePolicy alternative holding such a rule; copies are independent (each clones the rule).
struct ExternalRule {
  std::unique_ptr<RateRule> rule;

  explicit ExternalRule(std::unique_ptr<RateRule> r) : rule(std::move(r)) {}
  ExternalRule(const ExternalRule& other) : rule(other.rule->clone()) {}
  ExternalRule(ExternalRule&&) noexcept = default;
  ExternalRule& operator=(const ExternalRule& other) {
    if (this != &other) rule = other.rule->clone();
    return *this;
  }
  ExternalRule& operator=(ExternalRule&&) noexcept = default;
  ~ExternalRule() = default;

  double initial_lambda() const { return rule->initial_lambda(); }
  bool observe(const Observation& obs, double& lambda) { return rule->observe(obs, lambda); }
};

}  // namespace popsim
