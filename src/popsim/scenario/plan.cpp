#include "popsim/scenario/plan.hpp"

#include <algorithm>
#include <string>

#include "popsim/core/error.hpp"
#include "popsim/ensemble/ensemble.hpp"

namespace popsim {
namespace {

constexpr Uses kEnsembleUses = Uses::kAgents | Uses::kEnsemble;
constexpr Uses kValidationUses = Uses::kMeanfield | Uses::kAgents | Uses::kValidation;

}  // namespace

InputError sweep_point_error(const SweepPoint& point, const InputError& error) {
  if (point.overrides.empty()) return error;
  // A swept value is reported against its key, not against the --set it was applied as; a
  // problem in the file keeps its file and line.
  const InputLocation& where = error.where();
  const std::string set_prefix = "--set ";
  const bool swept_value = where.file == "command line" && where.key.rfind(set_prefix, 0) == 0;
  const std::string what =
      swept_value ? "key '" + where.key.substr(set_prefix.size()) + "': " + error.reason()
                  : std::string(error.what());
  return InputError(InputLocation{"command line", 0, "--sweep"},
                    "sweep point " + point.folder + ": " + what);
}

ScenarioDocument point_document(const ScenarioDocument& document, const SweepPoint& point,
                                std::vector<std::string>& notes) {
  ScenarioDocument at_point = document;
  try {
    at_point.set(point.overrides);
  } catch (const InputError& e) {
    throw sweep_point_error(point, e);
  }
  for (const std::string& note : at_point.notes())
    if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
  return at_point;
}

std::vector<PlannedPoint> plan_points(const ScenarioDocument& document,
                                      const std::vector<SweepAxis>& axes, Uses uses,
                                      const ScenarioLimits& limits,
                                      std::vector<std::string>& notes) {
  std::vector<PlannedPoint> planned;
  for (SweepPoint& point : expand_sweep(axes)) {
    const ScenarioDocument at_point = point_document(document, point, notes);
    try {
      planned.push_back({point, at_point.scenario(uses, limits)});
    } catch (const InputError& e) {
      throw sweep_point_error(point, e);
    }
  }
  return planned;
}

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
  for (PlannedPoint& planned : plan_points(document, axes, kEnsembleUses, limits, plan.notes)) {
    const int count = replicates.value_or(planned.scenario.ensemble.replicates);
    check_replicates(count, replicates ? "--replicates" : "ensemble.replicates");
    plan.ensembles.push_back({std::move(planned.point), std::move(planned.scenario), count});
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
