// What `popsim check --json` prints (docs/outputs.md lists the keys), shared by the command line
// and the Python module's check().
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "popsim/analysis/analysis.hpp"
#include "popsim/scenario/scenario.hpp"

namespace popsim {

// Why a number of the analysis is what it is, wherever it is not simply exact.
std::vector<std::string> analysis_notes(const Scenario& scenario, const GameAnalysis& analysis);

// The check's JSON object: scenario, name, n, game, protocol, contractivity, B, the Nash
// equilibria, rho_max, Algorithm 1's constants, with several populations the coupling and each
// population's bounds, and the notes.
nlohmann::ordered_json check_json(const Scenario& scenario, const ProblemAnalysis& analysis);

}  // namespace popsim
