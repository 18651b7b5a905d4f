#include "popsim/scenario/check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "popsim/agents/simulate.hpp"
#include "popsim/analysis/problem_check.hpp"
#include "popsim/meanfield/solver.hpp"

namespace popsim {
namespace {

constexpr Count kMaxAgents = 1'000'000'000'000;  // 10^12
constexpr long long kMaxReplicates = 10'000'000;

bool is_plain_folder_name(const std::string& name) {
  const auto control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos &&
         std::none_of(name.begin(), name.end(), control);
}

void check_rows(const TimeSpec& time, const ScenarioLimits& limits, Violations& out) {
  const double rows = time.horizon / time.output_step;
  const bool forced = limits.max_output_rows > ScenarioLimits::kDefaultOutputRows;
  if (rows > limits.max_output_rows)
    out.push_back({"time.output_step",
                   fmt::format("gives {:.0f} output rows; at most {:.0f} are allowed{}", rows,
                               limits.max_output_rows,
                               forced ? ""
                                      : " (--force allows up to 10^8; every row is kept in "
                                        "memory)")});
}

void check_ensemble(const EnsembleSpec& ensemble, Violations& out) {
  if (ensemble.replicates < 1 || ensemble.replicates > kMaxReplicates)
    out.push_back(
        {"ensemble.replicates", fmt::format("must be in 1..10^7, got {}", ensemble.replicates)});
}

void check_validation(const ValidateSpec& validate, Violations& out) {
  if (validate.N.size() < 2)
    out.push_back({"validate.N", "needs at least two population sizes to fit a slope"});
  for (std::size_t k = 0; k < validate.N.size(); ++k) {
    const Count N = validate.N[k];
    if (N < 1 || N > kMaxAgents) {
      out.push_back({"validate.N", fmt::format("sizes must be in 1..10^12, got {}", N)});
      break;
    }
    if (k > 0 && N <= validate.N[k - 1]) {
      out.push_back({"validate.N", "sizes must increase"});
      break;
    }
  }
  if (validate.replicates < 2 || validate.replicates > kMaxReplicates)
    out.push_back({"validate.replicates",
                   fmt::format("must be in 2..10^7 (a confidence interval needs 2), got {}",
                               validate.replicates)});
}

}  // namespace

Violations check_scenario(const Scenario& scenario, Uses uses, const ScenarioLimits& limits) {
  Violations out;
  if (!is_plain_folder_name(scenario.name))
    out.push_back({"name", "must be a plain folder name (no slashes or control characters)"});
  check_problem(scenario, out);
  if (!out.empty()) return out;  // the engines' checks need a well-formed problem
  check_rows(scenario.time, limits, out);
  if (includes(uses, Uses::kMeanfield)) check_meanfield(scenario, scenario.meanfield, out);
  if (includes(uses, Uses::kAgents)) check_agents(scenario, scenario.agents, out);
  if (includes(uses, Uses::kEnsemble)) check_ensemble(scenario.ensemble, out);
  if (includes(uses, Uses::kValidation)) check_validation(scenario.validate, out);
  return out;
}

void require_valid(const Scenario& scenario, Uses uses, const ScenarioLimits& limits) {
  const Violations problems = check_scenario(scenario, uses, limits);
  if (!problems.empty())
    throw InputError(scenario.origin.locate(problems.front().key), problems.front().message);
}

Uses uses_of_run(const Scenario& scenario) {
  Uses uses = Uses::kMeanfield;
  if (scenario.ensemble.present) uses = uses | Uses::kAgents | Uses::kEnsemble;
  if (scenario.validate.present) uses = uses | Uses::kMeanfield | Uses::kAgents | Uses::kValidation;
  return uses;
}

}  // namespace popsim
