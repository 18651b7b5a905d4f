#include "popsim/scenario/plan.hpp"

#include <algorithm>
#include <string>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"

namespace popsim {
namespace {

constexpr Uses kEnsembleUses = Uses::kAgents | Uses::kEnsemble;
constexpr Uses kValidationUses = Uses::kMeanfield | Uses::kAgents | Uses::kValidation;

// A sweep point's scenario; a bad swept key or value is reported against --sweep. The notes of
// the point's kind changes are added to `notes` (each once).
Scenario point_scenario(const ScenarioDocument& document, const SweepPoint& point,
                        const ScenarioLimits& limits, std::vector<std::string>& notes) {
  if (point.overrides.empty()) return document.scenario(kEnsembleUses, limits);
  try {
    ScenarioDocument at_point = document;
    at_point.set(point.overrides);
    for (const std::string& note : at_point.notes())
      if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
    return at_point.scenario(kEnsembleUses, limits);
  } catch (const InputError& e) {
    throw InputError(InputLocation{"command line", 0, "--sweep"},
                     "sweep point " + point.folder + ": " + e.what());
  }
}

}  // namespace

std::vector<AgentRun> EnsemblePlan::runs() const {
  std::vector<AgentRun> out;
  for (const PlannedEnsemble& e : ensembles) out.push_back(e.scenario.agent_run());
  return out;
}

std::vector<int> EnsemblePlan::replicates() const {
  std::vector<int> out;
  for (const PlannedEnsemble& e : ensembles) out.push_back(e.replicates);
  return out;
}

EnsemblePlan plan_ensembles(const ScenarioDocument& document, const std::vector<SweepAxis>& axes,
                            std::optional<int> replicates, const ScenarioLimits& limits) {
  EnsemblePlan plan;
  plan.axes = axes;
  for (SweepPoint& point : expand_sweep(axes)) {
    Scenario scenario = point_scenario(document, point, limits, plan.notes);
    const int count = replicates.value_or(scenario.ensemble.replicates);
    check_replicates(count, replicates ? "--replicates" : "ensemble.replicates");
    plan.ensembles.push_back({std::move(point), std::move(scenario), count});
  }
  return plan;
}

std::vector<Scenario> plan_validation(const ScenarioDocument& document,
                                      const std::vector<Count>& sizes,
                                      const ScenarioLimits& limits) {
  std::vector<Scenario> scenarios;
  for (Count N : sizes) {
    ScenarioDocument sized = document;
    sized.set(Override{"agents.N", std::to_string(N)});
    scenarios.push_back(sized.scenario(kValidationUses, limits));
  }
  return scenarios;
}

}  // namespace popsim
