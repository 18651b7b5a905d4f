// Batch plans as data: the scenario of every ensemble a command runs, derived from one document
// (scenario/document.hpp) without reading the file again. An ensemble command runs one ensemble
// per sweep point; a validation one per population size. The plan is all a runner needs:
// scenarios (with their seeds and methods), replicate counts and output folders.
#pragma once

#include <optional>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/scenario/check.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/scenario/sweep.hpp"

namespace popsim {

struct PlannedEnsemble {
  SweepPoint point;  // no overrides and folder "" when nothing is swept
  Scenario scenario;
  int replicates = 0;
};

struct EnsemblePlan {
  std::vector<SweepAxis> axes;
  std::vector<PlannedEnsemble> ensembles;
  std::vector<std::string> notes;  // of the points' kind changes (ScenarioDocument::notes), once

  std::vector<AgentRun> runs() const;
  std::vector<int> replicates() const;
};

// One ensemble per point of the sweep over `axes` (none: one ensemble): the document with the
// point's overrides on top, checked for what an ensemble uses; an error in a point names --sweep
// and the point. `replicates` overrides every point's ensemble.replicates (checked, naming
// --replicates).
EnsemblePlan plan_ensembles(const ScenarioDocument& document, const std::vector<SweepAxis>& axes,
                            std::optional<int> replicates, const ScenarioLimits& limits = {});

// One scenario per population size (agents.N = size, checked for what a validation uses).
std::vector<Scenario> plan_validation(const ScenarioDocument& document,
                                      const std::vector<Count>& sizes,
                                      const ScenarioLimits& limits = {});

}  // namespace popsim
