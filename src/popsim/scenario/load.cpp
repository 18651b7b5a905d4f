#include "popsim/scenario/load.hpp"

namespace popsim {

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides,
                       const ScenarioLimits& limits, Uses uses) {
  ScenarioDocument document = ScenarioDocument::from_file(path);
  document.set(overrides);
  return document.scenario(uses, limits);
}

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<Override>& overrides, const ScenarioLimits& limits,
                        Uses uses) {
  ScenarioDocument document = ScenarioDocument::from_text(text, source);
  document.set(overrides);
  return document.scenario(uses, limits);
}

}  // namespace popsim
