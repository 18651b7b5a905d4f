// Batch plans as data: the scenario of every ensemble a command runs, derived from one document
// (scenario/document.hpp) without reading the file again. An ensemble command runs one ensemble
// per sweep point; a validation one per population size. The plan is all a runner needs:
// scenarios (with their seeds and methods), replicate counts and output folders.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/scenario/check.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/scenario.hpp"
#include "popsim/scenario/sweep.hpp"

namespace popsim {

// The document with a sweep point's overrides; the notes of their kind changes are added to
// `notes` (each once). A bad swept key or value is reported against --sweep and the point.
ScenarioDocument point_document(const ScenarioDocument& document, const SweepPoint& point,
                                std::vector<std::string>& notes);
// An error found at a sweep point, named as such (unchanged when nothing is swept).
InputError sweep_point_error(const SweepPoint& point, const InputError& error);

struct PlannedPoint {
  SweepPoint point;  // no overrides and folder "" when nothing is swept
  Scenario scenario;
};

// One scenario per point of the sweep over `axes` (none: one point), checked for `uses`.
std::vector<PlannedPoint> plan_points(const ScenarioDocument& document,
                                      const std::vector<SweepAxis>& axes, Uses uses,
                                      const ScenarioLimits& limits,
                                      std::vector<std::string>& notes);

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
