// Loading a scenario in one call: the document, its overrides and the checks of what the command
// uses. Every error is an InputError naming the file, line and key.
#pragma once

#include <string>
#include <vector>

#include "popsim/scenario/check.hpp"
#include "popsim/scenario/document.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {},
                       const ScenarioLimits& limits = {}, Uses uses = Uses::kEverything);
// The same from text already in memory (`source` labels the messages).
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<Override>& overrides = {},
                        const ScenarioLimits& limits = {}, Uses uses = Uses::kEverything);

}  // namespace popsim
