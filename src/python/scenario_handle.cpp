#include "scenario_handle.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>

#include "popsim/core/error.hpp"

namespace popsim::python {
namespace {

constexpr Uses kEnsembleUses = Uses::kAgents | Uses::kEnsemble;
constexpr Uses kValidationUses = Uses::kMeanfield | Uses::kAgents | Uses::kValidation;

// A linear game of zeros with n strategies: it passes every check and is never run.
std::string stand_in_game(Index n) {
  const std::vector<std::string> zeros(static_cast<std::size_t>(n), "0");
  const std::vector<std::string> rows(static_cast<std::size_t>(n),
                                      fmt::format("[{}]", fmt::join(zeros, ",")));
  return fmt::format("{{kind = \"matrix\", A = [{}]}}", fmt::join(rows, ","));
}

}  // namespace

ScenarioHandle ScenarioHandle::from_file(const std::string& path) {
  return ScenarioHandle(ScenarioDocument::from_file(path), true, true);
}

ScenarioHandle ScenarioHandle::from_text(const std::string& text, const std::string& source,
                                         bool lines) {
  return ScenarioHandle(ScenarioDocument::from_text(text, source), false, lines);
}

template <class F>
auto ScenarioHandle::located(F&& f) const -> decltype(f()) {
  if (lines_) return f();
  try {
    return f();
  } catch (const InputError& e) {
    InputLocation where = e.where();
    if (where.file == source()) where.line = 0;
    throw InputError(where, e.reason());
  }
}

void ScenarioHandle::set(const std::string& key, const std::string& toml_value) {
  located([&] { document_.set(Override{key, toml_value}); });
}

std::string ScenarioHandle::to_toml() const {
  if (game_)
    throw InputError(InputLocation{"", 0, "game"},
                     "a game given as a Python object (Game.from_callable) has no TOML form; "
                     "to_toml() needs the scenario's [game] section");
  return document_.to_toml();
}

ScenarioDocument ScenarioHandle::readable() const {
  if (!game_) return document_;
  ScenarioDocument document = document_;
  document.set(Override{"game", stand_in_game(game_->size())});
  return document;
}

std::string ScenarioHandle::name_of(const Scenario& scenario) const {
  // A text's label ("<string>", "<dict>") is no name; a file's stem is the default name.
  if (!from_file_ && scenario.name == std::filesystem::path(source()).stem().string())
    return "scenario";
  return scenario.name;
}

void ScenarioHandle::finish(Scenario& scenario, Uses uses) const {
  scenario.name = name_of(scenario);
  if (!game_) return;
  scenario.game = *game_;
  require_valid(scenario, uses);
}

std::string ScenarioHandle::name() const {
  return located([&] { return name_of(readable().read()); });
}

Scenario ScenarioHandle::load(Uses uses) const {
  return located([&] {
    Scenario scenario = readable().scenario(uses);
    finish(scenario, uses);
    return scenario;
  });
}

EnsemblePlan ScenarioHandle::plan_ensembles(const std::vector<SweepAxis>& axes,
                                            std::optional<int> replicates) const {
  return located([&] {
    EnsemblePlan plan = popsim::plan_ensembles(readable(), axes, replicates);
    for (PlannedEnsemble& e : plan.ensembles) finish(e.scenario, kEnsembleUses);
    return plan;
  });
}

std::vector<Scenario> ScenarioHandle::plan_validation(const std::vector<Count>& sizes) const {
  return located([&] {
    std::vector<Scenario> scenarios = popsim::plan_validation(readable(), sizes);
    for (Scenario& scenario : scenarios) finish(scenario, kValidationUses);
    return scenarios;
  });
}

}  // namespace popsim::python
