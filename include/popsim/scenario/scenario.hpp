// A scenario: one experiment, as a scenario file describes it (docs/scenario.md). It is a Problem
// (model/problem.hpp: game, protocol, delays, initial state, rate policy, output grid) plus a name
// for its outputs, the settings of each engine, which parts `popsim run` runs, and where each
// value came from. Plain data: build one in code or read one (scenario/load.hpp), check it
// (scenario/check.hpp), and hand its parts to the engines.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "popsim/agents/simulate.hpp"
#include "popsim/core/error.hpp"
#include "popsim/core/types.hpp"
#include "popsim/meanfield/solver.hpp"
#include "popsim/model/problem.hpp"

namespace popsim {

struct EnsembleSpec {
  bool present = false;  // the file has an [ensemble] section (popsim run runs it)
  int replicates = 64;
};

struct ValidateSpec {
  bool present = false;  // the file has a [validate] section (popsim run runs it)
  std::vector<Count> N = {1000, 10000, 100000};
  int replicates = 32;
};

// Where each key of a scenario was given, so that a check's key path becomes a file and line.
// Empty for a scenario built in code (messages then name the key path alone).
struct ScenarioOrigin {
  std::string file;
  std::map<std::string, long> lines;  // dotted key or table -> its 1-based line in the file
  std::set<std::string> overridden;   // keys given on the command line (--set)
  // Values the file gave through another key: the delay matrix delays.d comes from
  // delays.scale when delays.kind = "abs_diff", for instance.
  std::map<std::string, std::string> aliases;

  // The location of key path `key` ("delays.d[2][0]" is looked up as delays.d): the line of the
  // key, else of its nearest enclosing table, in `file`; or "command line" and "--set KEY".
  InputLocation locate(const std::string& key) const;
};

struct Scenario : Problem {
  std::string name = "scenario";  // output folder name; a file's default: its stem
  std::string source;             // path it was read from ("" when built in code)

  MeanfieldSpec meanfield;
  AgentSpec agents;
  EnsembleSpec ensemble;
  ValidateSpec validate;

  ScenarioOrigin origin;

  // The problem and the agents' settings, as ensembles take them.
  AgentRun agent_run() const { return {*this, agents}; }
};

// One `--set KEY=VALUE` override; VALUE is parsed as a TOML value (so 1e6, [0.5, 0.5], "smith").
struct Override {
  std::string key;
  std::string value;
};

// Limits that protect users from typos with absurd consequences; `popsim --force` raises them.
struct ScenarioLimits {
  static constexpr double kDefaultOutputRows = 1e6;
  static constexpr double kForcedOutputRows = 1e8;
  double max_output_rows = kDefaultOutputRows;  // time.horizon / time.output_step
  static ScenarioLimits forced() { return {kForcedOutputRows}; }
};

}  // namespace popsim
