// A scenario: one experiment as read from a TOML file (see INTERFACE.md and README.md for the
// schema). Plain data, validated by the loader; nothing here knows about files afterwards
// except `source` and `name`, which label the outputs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "popsim/core/types.hpp"
#include "popsim/model/delays.hpp"
#include "popsim/model/game.hpp"
#include "popsim/model/protocol.hpp"
#include "popsim/model/rate/rate_spec.hpp"

namespace popsim {

struct TimeSpec {
  double horizon = 30.0;
  double output_step = 0.1;
};

struct MeanfieldSpec {
  double step = 0.01;
};

struct AgentsSpec {
  Count N = 100000;
  std::uint64_t seed = 1;
  std::string method = "exact";  // "exact" | "tau-leap"
  double tau = 0.002;
  double control_step = 0.01;
};

struct EnsembleSpec {
  bool present = false;  // the file has an [ensemble] section (popsim run runs it)
  int replicates = 64;
};

struct ValidateSpec {
  bool present = false;  // the file has a [validate] section (popsim run runs it)
  std::vector<Count> N = {1000, 10000, 100000};
  int replicates = 32;
};

struct Scenario {
  std::string name;    // output folder name; default: the file's stem
  std::string source;  // path it was read from

  Game game = Game::rps(1.0, 2.0);
  Protocol protocol{Smith{}};
  Delays delays;
  Vector x0;

  RateSpec rate;
  TimeSpec time;
  MeanfieldSpec meanfield;
  AgentsSpec agents;
  EnsembleSpec ensemble;
  ValidateSpec validate;

  Index strategies() const { return game.size(); }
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

// Reads and validates a scenario; throws InputError naming file, line and key.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {},
                       const ScenarioLimits& limits = {});
// The same from text already in memory (`source` labels the messages).
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<Override>& overrides = {},
                        const ScenarioLimits& limits = {});

}  // namespace popsim
