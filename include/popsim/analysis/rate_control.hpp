// The revision rates of a problem's populations while an engine runs: one policy per
// population (population p observes its own block: its in-game shares x^p / m_p, its payoffs
// and its transit share y^p / m_p, so that a policy sees what it would see of a population of
// its own), or one shared policy whose rate lambda(t) every population follows at kappa_p
// lambda(t). The shared policy observes the population as a whole: for classes sharing one game
// (Coupling::kShared) the aggregate state sum_p x^p with its payoffs; for a multi-population
// game the blocks side by side, its storage function summed over them. With one population
// this is exactly that population's policy. Both engines observe through it: after every
// mean-field step, every control step of the agents.
#pragma once

#include <optional>
#include <vector>

#include "popsim/model/problem.hpp"
#include "popsim/model/rate/policy.hpp"

namespace popsim {

class RateControl {
 public:
  // The problem must pass check_problem (analysis/problem_check.hpp).
  explicit RateControl(const Problem& problem);
  // With these policies, one per population (no shared rate), instead of the problem's specs:
  // for callers that run the same problem at many rates (the predictive policy's model).
  RateControl(const Problem& problem, std::vector<RatePolicy> own);

  int populations() const { return static_cast<int>(masses_.size()); }
  double lambda(int population) const;
  // The state at time t: x the flat in-game shares (of all agents), p = F(x), transit[q] the
  // share of all agents in transit of population q. True when some rate changed (in force from
  // t on). `view`: the engine's agents in transit, for the policies that predict (one
  // population only; ignored otherwise).
  bool observe(Time t, const Vector& x, const Vector& p, const double* transit,
               const TransitView* view = nullptr);
  // Every rate of a population in force, starting with [0, lambda_0].
  std::vector<RateUpdate> updates(int population) const;
  // The computation of the policies' own decisions, summed over the populations.
  RuleWork work() const;

 private:
  Layout layout_;
  Coupling coupling_;
  std::vector<double> masses_;
  std::vector<double> kappa_;
  std::vector<RatePolicy> own_;  // one per population, unless shared
  std::optional<RatePolicy> shared_;
  Vector x_, p_;  // scratch for a block or the aggregate
};

}  // namespace popsim
